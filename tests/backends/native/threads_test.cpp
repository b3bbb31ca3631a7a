// One const Robot shared by two threads, each with its own Solver and workspace (the library's
// threading contract, README "Lifetimes and workspaces"), and by BatchSolver's threads: every
// result must equal, bit for bit, that of a serial run; a batch stops from its progress and from
// another thread. The restart count binds (no time budget), so a run is deterministic. In
// the TSan configuration (scripts/sanitizer-build.sh tsan) this test is also the data-race check.
#include <gtest/gtest.h>

#include <atomic>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "screwik/backends/native.hpp"
#include "screwik/batch.hpp"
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

// BatchSolver's pool: helper threads started for each batch, one workspace each, progress calls
// serialised, reused from batch to batch. Results equal the serial ones.
TEST(NativeThreads, BatchSolverThreadsWithProgressGetTheSerialResults) {
  register_native_backends();
  const Robot robot = builtin_robot("wam7r");
  const std::vector<Target> targets = random_targets(robot, 12, 5, InitialGuess::kRandom);
  const std::vector<SolveResult> serial = solve_all(robot, "lm", targets);
  const Solver solver = make_solver("lm");
  SolverOptions options;
  options.max_restarts = 2;
  std::size_t calls = 0, last = 0;
  BatchControl control;
  control.progress = [&](std::size_t done, std::size_t) {
    ++calls;
    last = done;
  };
  BatchSolver batch(solver, robot, 3);
  std::vector<SolveResult> results;
  for (int round = 0; round < 2; ++round) {
    batch.solve(targets, options, results, control);
    expect_identical(serial, results, "batch, round " + std::to_string(round));
  }
  EXPECT_EQ(calls, 2 * targets.size());
  EXPECT_EQ(last, targets.size());
}

// The two ways a batch is stopped: from its progress, on a solving thread, and from another
// thread (what Ctrl-C does from Python), while three threads solve. Each solve in progress ends
// with status stopped, none is started after, and the batch says so.
TEST(NativeThreads, ABatchStopsFromItsProgressAndFromAnotherThread) {
  register_native_backends();
  const Robot robot = builtin_robot("wam7r");
  std::vector<Target> targets = random_targets(robot, 60, 6, InitialGuess::kRandom);
  Eigen::Matrix4d unreachable = Eigen::Matrix4d::Identity();
  unreachable(0, 3) = 100.0 * robot.length_scale();  // every restart of it runs to its end
  for (std::size_t i = 0; i < targets.size(); i += 2) targets[i].pose = unreachable;
  const Solver solver = make_solver("lm");
  SolverOptions options;
  options.max_restarts = 50;
  BatchSolver batch(solver, robot, 3);
  std::vector<SolveResult> results;
  for (const bool from_progress : {true, false}) {
    SCOPED_TRACE(from_progress ? "stopped from progress" : "stopped from another thread");
    std::stop_source stop;
    std::atomic<std::size_t> progressed{0};
    BatchControl control;
    control.stop = stop.get_token();
    control.progress = [&](std::size_t done, std::size_t) {
      progressed.store(done);
      if (from_progress && done == 4) stop.request_stop();
    };
    std::jthread stopper;
    if (!from_progress) {
      stopper = std::jthread([&] {
        while (progressed.load() < 4) std::this_thread::yield();
        stop.request_stop();
      });
    }
    const BatchSummary summary = batch.solve(targets, options, results, control);
    EXPECT_TRUE(summary.stopped);
    EXPECT_GE(summary.solved, 4u);
    EXPECT_LT(summary.solved, targets.size());
    std::size_t stopped = 0;
    for (const SolveResult& result : results) stopped += result.status == SolveStatus::kStopped;
    EXPECT_EQ(stopped, targets.size() - summary.solved);
  }
}

}  // namespace
}  // namespace screwik
