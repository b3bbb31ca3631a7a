// WorkspacePool: one workspace per thread solving at once, each lent and given back, also when the
// solve throws; solves through the pool from several threads equal serial solves. In the TSan
// configuration (scripts/sanitizer-build.sh tsan) this test is also the pool's data-race check.
#include "screwik/workspace_pool.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>
#include <vector>

#include "screwik/backends/native.hpp"
#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/random_targets.hpp"
#include "screwik/registry.hpp"

namespace screwik {
namespace {

class WorkspacePoolTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { register_native_backends(); }
};

SolveResult solve_with(const Solver& solver, WorkspacePool& pool, const Robot& robot,
                       const Target& target, const SolverOptions& options,
                       const SearchHooks& hooks = {}) {
  SolveResult result;
  const WorkspacePool::Lease ws(pool);
  solver.solve(Objective(robot, target.pose), *target.seed, options, hooks, *ws, result);
  return result;
}

TEST_F(WorkspacePoolTest, OneThreadReusesOneWorkspace) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  WorkspacePool pool(solver, robot);
  EXPECT_EQ(pool.idle(), 1u);
  {
    const WorkspacePool::Lease first(pool);
    EXPECT_EQ(pool.idle(), 0u);
    {
      const WorkspacePool::Lease second(pool);  // none idle: a new one
      EXPECT_EQ(pool.idle(), 0u);
    }
    EXPECT_EQ(pool.idle(), 1u);
  }
  EXPECT_EQ(pool.idle(), 2u);
}

TEST_F(WorkspacePoolTest, AWorkspaceComesBackWhenTheSolveThrows) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  WorkspacePool pool(solver, robot);
  const std::vector<Target> targets = random_targets(robot, 1, 3, InitialGuess::kNominal);
  SearchHooks hooks;
  hooks.accept = [](const Eigen::Ref<const Eigen::VectorXd>&) -> bool {
    throw std::runtime_error("accept failed");
  };
  EXPECT_THROW(solve_with(solver, pool, robot, targets[0], {}, hooks), std::runtime_error);
  EXPECT_EQ(pool.idle(), 1u);
  EXPECT_TRUE(solve_with(solver, pool, robot, targets[0], {}).converged());
}

TEST_F(WorkspacePoolTest, ThreadsSolvingAtOnceGetTheSerialResults) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  const std::vector<Target> targets = random_targets(robot, 12, 4, InitialGuess::kRandom);
  SolverOptions options;
  options.max_restarts = 2;
  WorkspacePool pool(solver, robot);
  std::vector<SolveResult> serial;
  for (const Target& target : targets)
    serial.push_back(solve_with(solver, pool, robot, target, options));

  constexpr int kThreads = 3;
  std::vector<std::vector<SolveResult>> results(kThreads);
  {
    std::vector<std::jthread> threads;
    for (int t = 0; t < kThreads; ++t) {
      threads.emplace_back([&, t] {
        for (const Target& target : targets) {
          results[t].push_back(solve_with(solver, pool, robot, target, options));
        }
      });
    }
  }
  EXPECT_LE(pool.idle(), static_cast<std::size_t>(kThreads));
  EXPECT_GE(pool.idle(), 1u);
  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(results[t].size(), serial.size());
    for (std::size_t i = 0; i < serial.size(); ++i) {
      EXPECT_EQ(results[t][i].q, serial[i].q) << "thread " << t << ", target " << i;
      EXPECT_EQ(results[t][i].status, serial[i].status) << "thread " << t << ", target " << i;
    }
  }
}

}  // namespace
}  // namespace screwik
