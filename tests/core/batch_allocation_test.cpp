// A batch allocates nothing per target once warmed up (counted by support/allocation_counter, in
// an executable of its own since the allocator replacement is global).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "screwik/backends/native.hpp"
#include "screwik/batch.hpp"
#include "screwik/model_file.hpp"
#include "screwik/posture.hpp"
#include "screwik/random_targets.hpp"
#include "support/allocation_counter.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

// On the calling thread alone (one thread) a warmed-up batch allocates nothing at all.
TEST(BatchAllocation, OneThreadAllocatesNothingAfterWarmUp) {
  BackendRegistry registry;
  register_native_backends(registry);
  const Solver solver({registry.make("lm")});
  const Robot robot = builtin_robot("ur5");
  std::vector<Target> targets = random_targets(robot, 100, 11, InitialGuess::kNominal);
  for (std::size_t i = 0; i < targets.size(); i += 2) targets[i].seed.reset();
  SolverOptions options;
  options.max_restarts = 20;
  BatchSolver batch(solver, robot, 1);
  std::vector<SolveResult> results;
  batch.solve(targets, options, results);  // warm-up
  int restarted = 0;
  for (const SolveResult& result : results) restarted += result.restart > 0;
  EXPECT_GT(restarted, 0) << "no restart happened: the test shows less";
  const long count = test::allocations_during([&] { batch.solve(targets, options, results); });
  EXPECT_EQ(count, 0);
}

// The posture steps after each solve (a redundant arm, the manipulability increased) allocate
// nothing either.
TEST(BatchAllocation, PostureStepsAllocateNothing) {
  BackendRegistry registry;
  register_native_backends(registry);
  const Solver solver({registry.make("lm")});
  const Robot robot = builtin_robot("wam7r");
  const std::vector<Target> targets = random_targets(robot, 20, 5, InitialGuess::kRandom);
  SolverOptions options;
  options.max_restarts = 20;
  options.posture.kind = PostureKind::kManipulability;
  // No budget: the posture's default of 5 ms would let the machine's load decide which runs end
  // by time, and so which messages the warm-up has made room for.
  options.time_budget_ms = std::numeric_limits<double>::infinity();
  BatchSolver batch(solver, robot, 1);
  std::vector<SolveResult> results;
  batch.solve(targets, options, results);  // warm-up
  int steps = 0;
  for (const SolveResult& result : results) steps += result.posture_steps;
  EXPECT_GT(steps, 0) << "no posture step was kept: the test shows less";
  const long count = test::allocations_during([&] { batch.solve(targets, options, results); });
  EXPECT_EQ(count, 0);
}

// The manipulability gradient and the null-space step on a chain of 12 joints, where Eigen's
// dynamic-size products and decompositions would take their heap paths.
TEST(BatchAllocation, PostureGradientOfALongChainAllocatesNothing) {
  std::mt19937_64 rng(5);
  test::RandomChainOptions chain;
  chain.min_dof = chain.max_dof = 12;
  const Robot robot = test::random_chain(rng, chain);
  PostureWorkspace posture(robot);
  posture.prepare(robot, PostureOptions{});
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < 8; ++k) qs.push_back(test::random_configuration(robot, rng));
  double sum = 0.0;
  const long count = test::allocations_during([&] {
    for (const Eigen::VectorXd& q : qs) {
      sum += posture.cost_gradient(robot, PostureKind::kManipulability, q).sum();
      posture.descend(robot, PostureKind::kManipulability, q);
    }
  });
  EXPECT_EQ(count, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

// With helper threads, starting them allocates, but no more for four times the targets.
TEST(BatchAllocation, TwoThreadsAllocateNothingPerTarget) {
  BackendRegistry registry;
  register_native_backends(registry);
  const Solver solver({registry.make("lm")});
  const Robot robot = builtin_robot("ur5");
  const std::vector<Target> targets = random_targets(robot, 400, 12, InitialGuess::kNominal);
  const std::vector<Target> few(targets.begin(), targets.begin() + 100);
  BatchSolver batch(solver, robot, 2);
  std::vector<SolveResult> results;
  batch.solve(targets, {}, results);  // warm-up, every target
  std::vector<SolveResult> few_results;
  batch.solve(few, {}, few_results);
  const long many_count = test::allocations_during([&] { batch.solve(targets, {}, results); });
  const long few_count = test::allocations_during([&] { batch.solve(few, {}, few_results); });
  EXPECT_EQ(many_count, few_count);
  EXPECT_LE(many_count, 8) << "more than starting one helper thread takes";
}

}  // namespace
}  // namespace screwik
