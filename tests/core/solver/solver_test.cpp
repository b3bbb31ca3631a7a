// The Solver: fallback chains, reproducible restarts, budgets, threads.
#include "screwik/solver.hpp"

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "screwik/backends.hpp"
#include "screwik/configuration_sampler.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/paper_reference.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

bool reached(const Robot& robot, const Eigen::Matrix4d& target, const SolveResult& result,
             const SolveOptions& options) {
  const PoseError error = pose_error(forward_kinematics(robot, result.q), target);
  return error.rotation <= options.tol_rot && error.position <= options.position_tolerance(robot) &&
         robot.within_limits(result.q);
}

// A UR5 target and seed from which NICCD alone does not converge (Simulation III has ~5 %).
std::pair<Eigen::Matrix4d, Eigen::VectorXd> hard_ur5_case() {
  const Robot robot = builtin_robot("ur5");
  const auto niccd = make_backend("niccd");
  std::mt19937_64 rng(2024);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Matrix4d target =
        forward_kinematics(robot, test::random_configuration(robot, rng));
    const Eigen::VectorXd seed = test::random_configuration(robot, rng);
    if (!niccd->solve(Objective(robot, target), seed).converged()) return {target, seed};
  }
  ADD_FAILURE() << "no hard case found";
  return {};
}

TEST(Solver, NameJoinsTheChain) {
  EXPECT_EQ(make_solver("ccd+niccd+nr").name(), "ccd+niccd+nr");
  EXPECT_EQ(make_solver("niccd").chain().size(), 1u);
}

TEST(Solver, MalformedChainsAreErrors) {
  EXPECT_THROW(Solver({}), InputError);
  EXPECT_THROW(make_solver("niccd++nr"), InputError);
  EXPECT_THROW(make_solver("+niccd"), InputError);
  try {
    make_solver("niccd+no-such-backend");
    FAIL();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no-such-backend"), std::string::npos);
    EXPECT_NE(message.find("niccd"), std::string::npos);  // lists the registered names
  }
}

TEST(Solver, FallsBackToTheNextBackendWhenTheFirstFails) {
  const Robot robot = builtin_robot("ur5");
  const test::PaperRobot& paper = test::paper_robot("ur5");
  SolverOptions options;
  options.solve.max_iterations = 30;  // CCD cannot reach 1e-9 in 30 sweeps; NICCD can
  const SolveResult result =
      make_solver("ccd+niccd")
          .solve(Objective(robot, paper.T_goal_computed), paper.theta_in.at("in2"), options);
  EXPECT_TRUE(result.converged()) << result.brief_report();
  EXPECT_EQ(result.backend, "niccd");
  EXPECT_EQ(result.restart, 0);
  EXPECT_TRUE(reached(robot, paper.T_goal_computed, result, options.solve));
  EXPECT_GT(result.iterations, 30);  // CCD's 30 sweeps count too
}

TEST(Solver, RestartsRescueAFailedSeedReproducibly) {
  const Robot robot = builtin_robot("ur5");
  const auto [target, seed] = hard_ur5_case();
  SolverOptions options;
  options.max_restarts = 50;
  options.random_seed = 17;
  const Solver solver = make_solver("niccd");
  const SolveResult first = solver.solve(Objective(robot, target), seed, options);
  ASSERT_TRUE(first.converged()) << first.brief_report();
  EXPECT_GT(first.restart, 0);
  EXPECT_EQ(first.restarts, first.restart);  // it stops at the first restart that converges
  EXPECT_TRUE(reached(robot, target, first, options.solve));
  const SolveResult again = solver.solve(Objective(robot, target), seed, options);
  EXPECT_EQ(again.q, first.q);
  EXPECT_EQ(again.restart, first.restart);
  EXPECT_EQ(again.iterations, first.iterations);

  // Restart k starts from the k-th configuration of the generator seeded by random_seed.
  ConfigurationSampler sampler(options.random_seed);
  Eigen::VectorXd kth;
  for (int k = 1; k <= first.restart; ++k) kth = sampler.sample(robot);
  SolveResult direct = make_backend("niccd")->solve(Objective(robot, target), kth, options.solve);
  EXPECT_EQ(direct.q, first.q);
}

TEST(Solver, WithoutRestartsAFailureIsReportedWithTheBestPose) {
  const Robot robot = builtin_robot("ur5");
  const auto [target, seed] = hard_ur5_case();
  const SolveResult result = make_solver("niccd").solve(Objective(robot, target), seed);
  EXPECT_FALSE(result.converged());
  EXPECT_EQ(result.restart, 0);
  EXPECT_TRUE(result.q.allFinite());
  EXPECT_FALSE(reached(robot, target, result, SolveOptions{}));
}

TEST(Solver, AnUnreachableTargetSpendsEveryRestartAndCountsThem) {
  const Robot robot = builtin_robot("ur5");
  Eigen::Matrix4d far = robot.home();
  far.topRightCorner<3, 1>() = Eigen::Vector3d(5000, 0, 0);  // beyond UR5's reach
  SolverOptions options;
  options.max_restarts = 4;
  options.solve.max_iterations = 10;
  const SolveResult result =
      make_solver("niccd+nr").solve(Objective(robot, far), robot.nominal_configuration(), options);
  EXPECT_FALSE(result.converged());
  EXPECT_EQ(result.restarts, 4);
  EXPECT_GE(result.restart, 0);
  EXPECT_LE(result.restart, 4);
  EXPECT_EQ(result.iterations, 5 * 2 * 10);  // 5 starts × 2 backends × 10 iterations
}

TEST(Solver, SpentTimeBudgetEndsWithTimeLimit) {
  const Robot robot = builtin_robot("ur5");
  const auto [target, seed] = hard_ur5_case();
  SolverOptions options;
  options.max_restarts = 1000000;
  options.solve.time_budget_ms = 0.0;
  const SolveResult result = make_solver("niccd").solve(Objective(robot, target), seed, options);
  EXPECT_EQ(result.status, SolveStatus::kTimeLimit);
  EXPECT_TRUE(result.q.allFinite());
}

TEST(Solver, InvalidInputStopsTheChainAtOnce) {
  const Robot robot = builtin_robot("ur5");
  SolverOptions options;
  options.solve.settings = {{"bogus", "1"}};
  const SolveResult result =
      make_solver("niccd+nr")
          .solve(Objective(robot, robot.home()), robot.nominal_configuration(), options);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("bogus"), std::string::npos);
}

TEST(Solver, RandomMixedChainsAreSolvedWithRestartsAndAFallback) {
  // The chains on which a single NICCD seed succeeds about 2 times in 3 (tests/backends/niccd).
  // Restarts alone leave NICCD short on 6 of these 100 (it creeps along a flat valley of f near
  // some of their solutions, to within 1e-4…1 mm); NR as the fallback, or first, solves them all.
  std::mt19937_64 rng(7);
  const Solver solver = make_solver("niccd+nr");
  SolverOptions options;
  options.max_restarts = 50;
  options.solve.max_iterations = 50;
  int solved = 0;
  std::string failures;
  for (int trial = 0; trial < 100; ++trial) {
    const Robot robot = test::random_chain(rng, {.min_dof = 6, .max_dof = 8, .limits = false});
    const Eigen::Matrix4d target =
        forward_kinematics(robot, test::random_configuration(robot, rng));
    const SolveResult result =
        solver.solve(Objective(robot, target), test::random_configuration(robot, rng), options);
    const bool ok = result.converged() && reached(robot, target, result, options.solve);
    solved += ok;
    if (!ok) failures += "trial " + std::to_string(trial) + ": " + result.brief_report() + "\n";
  }
  EXPECT_GE(solved, 99) << failures;
}

TEST(Solver, LmWithRestartsSolvesRandomMixedChainsWithLimits) {
  // The default solver on issue 4's chains (5–8 mixed joints, limits, nominal seed), at the strict
  // tolerance, with the restart count as the only bound, so the outcome is deterministic.
  // Observed: 300 of 300, a mean of about 0.5 restarts (tests/benchmarks: SolveMixedChains).
  std::mt19937_64 rng(31);
  const Solver solver = make_solver("lm");
  SolverOptions options;
  options.max_restarts = 50;
  int solved = 0;
  std::string failures;
  for (int trial = 0; trial < 300; ++trial) {
    const Robot robot = test::random_chain(rng, {.min_dof = 5, .max_dof = 8});
    const Eigen::Matrix4d target =
        forward_kinematics(robot, test::random_configuration(robot, rng));
    const SolveResult result =
        solver.solve(Objective(robot, target), robot.nominal_configuration(), options);
    const bool ok = result.converged() && reached(robot, target, result, options.solve);
    solved += ok;
    if (!ok) failures += "trial " + std::to_string(trial) + ": " + result.brief_report() + "\n";
  }
  EXPECT_EQ(solved, 300) << failures;
}

TEST(Solver, ConcurrentSolvesMatchSerialOnes) {
  const Robot robot = builtin_robot("wam7r");
  const Solver solver = make_solver("nr+niccd");
  std::mt19937_64 rng(4);
  std::vector<Eigen::Matrix4d> targets;
  std::vector<Eigen::VectorXd> seeds;
  for (int k = 0; k < 30; ++k) {
    targets.push_back(forward_kinematics(robot, test::random_configuration(robot, rng)));
    seeds.push_back(test::random_configuration(robot, rng));
  }
  SolverOptions options;
  options.max_restarts = 5;
  auto run = [&](int first, int count, std::vector<Eigen::VectorXd>& out) {
    auto ws = solver.make_workspace(robot);
    SolveResult result;
    for (int k = first; k < first + count; ++k) {
      solver.solve(Objective(robot, targets[k]), seeds[k], options, *ws, result);
      out[static_cast<std::size_t>(k)] = result.q;
    }
  };
  std::vector<Eigen::VectorXd> serial(30), parallel(30);
  run(0, 30, serial);
  std::thread a(run, 0, 15, std::ref(parallel));
  std::thread b(run, 15, 15, std::ref(parallel));
  a.join();
  b.join();
  for (int k = 0; k < 30; ++k) EXPECT_EQ(serial[k], parallel[k]) << k;
}

}  // namespace
}  // namespace screwik
