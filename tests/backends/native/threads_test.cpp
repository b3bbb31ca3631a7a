// One const Robot shared by two threads, each with its own Solver and workspace (the library's
// threading contract, README "Lifetimes and workspaces"): every result must equal, bit for bit,
// that of a serial run. The restart count binds (no time budget), so a run is deterministic. In
// the TSan configuration (scripts/sanitizer-build.sh tsan) this test is also the data-race check.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "screwik/backends/native.hpp"
#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/random_targets.hpp"
#include "screwik/registry.hpp"
#include "screwik/solver.hpp"

namespace screwik {
namespace {

std::vector<SolveResult> solve_all(const Robot& robot, const std::string& chain,
                                   const std::vector<Target>& targets) {
  const Solver solver = make_solver(chain);
  auto workspace = solver.make_workspace(robot);
  SolverOptions options;
  options.max_restarts = 2;
  std::vector<SolveResult> results(targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i) {
    solver.solve(Objective(robot, targets[i].pose), *targets[i].seed, options, *workspace,
                 results[i]);
  }
  return results;
}

void expect_identical(const std::vector<SolveResult>& serial, const std::vector<SolveResult>& other,
                      const std::string& what) {
  ASSERT_EQ(serial.size(), other.size()) << what;
  for (std::size_t i = 0; i < serial.size(); ++i) {
    SCOPED_TRACE(what + ", target " + std::to_string(i));
    EXPECT_EQ(serial[i].status, other[i].status);
    EXPECT_EQ(serial[i].q, other[i].q);  // exact: the same arithmetic in the same order
    EXPECT_EQ(serial[i].f, other[i].f);
    EXPECT_EQ(serial[i].err_rot, other[i].err_rot);
    EXPECT_EQ(serial[i].err_pos, other[i].err_pos);
    EXPECT_EQ(serial[i].iterations, other[i].iterations);
    EXPECT_EQ(serial[i].backend, other[i].backend);
    EXPECT_EQ(serial[i].restart, other[i].restart);
  }
}

TEST(NativeThreads, TwoThreadsSharingOneRobotGetTheSerialResults) {
  register_native_backends();
  const Robot robot = builtin_robot("wam7r");
  const std::vector<Target> targets = random_targets(robot, 12, 5, InitialGuess::kRandom);
  for (const std::string chain : {"lm", "niccd+nr", "iccd", "ccd"}) {
    const std::vector<SolveResult> serial = solve_all(robot, chain, targets);
    int converged = 0;
    for (const SolveResult& result : serial) converged += result.converged() ? 1 : 0;
    // Some results must be solutions, or the comparison would only compare failures.
    if (chain == "lm" || chain == "niccd+nr") EXPECT_GT(converged, 0) << chain;

    std::vector<SolveResult> first, second;
    std::thread a([&] { first = solve_all(robot, chain, targets); });
    std::thread b([&] { second = solve_all(robot, chain, targets); });
    a.join();
    b.join();
    expect_identical(serial, first, chain + ", thread 1");
    expect_identical(serial, second, chain + ", thread 2");
  }
}

}  // namespace
}  // namespace screwik
