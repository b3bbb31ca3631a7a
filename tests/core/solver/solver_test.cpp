// The Solver: fallback chains, reproducible restarts, budgets, threads.
#include "screwik/solver.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <string>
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
             const RunOptions& options) {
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
  options.max_iterations = 30;  // CCD cannot reach 1e-9 in 30 sweeps; NICCD can
  const SolveResult result =
      make_solver("ccd+niccd")
          .solve(Objective(robot, paper.T_goal_computed), paper.theta_in.at("in2"), options);
  EXPECT_TRUE(result.converged()) << result.brief_report();
  EXPECT_EQ(result.backend, "niccd");
  EXPECT_EQ(result.restart, 0);
  EXPECT_TRUE(reached(robot, paper.T_goal_computed, result, options));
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
  EXPECT_TRUE(reached(robot, target, first, options));
  const SolveResult again = solver.solve(Objective(robot, target), seed, options);
  EXPECT_EQ(again.q, first.q);
  EXPECT_EQ(again.restart, first.restart);
  EXPECT_EQ(again.iterations, first.iterations);

  // Restart k starts from the k-th configuration of the generator seeded by random_seed.
  ConfigurationSampler sampler(options.random_seed);
  Eigen::VectorXd kth;
  for (int k = 1; k <= first.restart; ++k) kth = sampler.sample(robot);
  SolveResult direct = make_backend("niccd")->solve(Objective(robot, target), kth, options);
  EXPECT_EQ(direct.q, first.q);
}

TEST(Solver, WithoutRestartsAFailureIsReportedWithTheBestPose) {
  const Robot robot = builtin_robot("ur5");
  const auto [target, seed] = hard_ur5_case();
  SolverOptions options;
  options.max_restarts = 0;
  const SolveResult result = make_solver("niccd").solve(Objective(robot, target), seed, options);
  EXPECT_FALSE(result.converged());
  EXPECT_EQ(result.restart, 0);
  EXPECT_TRUE(result.q.allFinite());
  EXPECT_FALSE(reached(robot, target, result, options));
}

TEST(Solver, AnUnreachableTargetSpendsEveryRestartAndCountsThem) {
  const Robot robot = builtin_robot("ur5");
  Eigen::Matrix4d far = robot.home();
  far.topRightCorner<3, 1>() = Eigen::Vector3d(5000, 0, 0);  // beyond UR5's reach
  SolverOptions options;
  options.max_restarts = 4;
  options.max_iterations = 10;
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
  options.time_budget_ms = 0.0;
  const SolveResult result = make_solver("niccd").solve(Objective(robot, target), seed, options);
  EXPECT_EQ(result.status, SolveStatus::kTimeLimit);
  EXPECT_TRUE(result.q.allFinite());
}

TEST(Solver, InvalidInputStopsTheChainAtOnce) {
  const Robot robot = builtin_robot("ur5");
  Eigen::VectorXd seed = robot.nominal_configuration();
  seed[3] = std::numeric_limits<double>::quiet_NaN();
  const SolveResult result = make_solver("niccd+nr").solve(Objective(robot, robot.home()), seed);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(result.restarts, 0);
  EXPECT_NE(result.message.find("NaN"), std::string::npos) << result.message;
}

// Settings are parsed once, when the solver is made: an unscoped key goes to every backend of the
// chain, a scoped one ("niccd.max_inner") to that backend alone, and a scoped key overrides an
// unscoped one for its backend.
TEST(Solver, SettingsAreScopedToOneBackendOrGivenToAll) {
  const auto message_of = [](const std::string& chain, const BackendSettings& settings) {
    try {
      make_solver(chain, settings);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(message_of("lm+niccd", {{"niccd.max_inner", "5"}}), "");
  EXPECT_EQ(message_of("nr+niccd", {{"stall_iterations", "3"}}), "");
  const std::string unscoped = message_of("lm+niccd", {{"max_inner", "5"}});
  EXPECT_NE(unscoped.find("'lm'"), std::string::npos) << unscoped;
  EXPECT_NE(unscoped.find("max_inner"), std::string::npos) << unscoped;
  const std::string elsewhere = message_of("lm", {{"niccd.max_inner", "5"}});
  EXPECT_NE(elsewhere.find("niccd.max_inner"), std::string::npos) << elsewhere;
  EXPECT_NE(elsewhere.find("not in the chain"), std::string::npos) << elsewhere;
  const std::string overridden =
      message_of("nr+niccd", {{"epsilon_2", "1e-9"}, {"nr.epsilon_2", "-1"}});
  EXPECT_NE(overridden.find("'nr'"), std::string::npos) << overridden;
  EXPECT_NE(overridden.find("epsilon_2"), std::string::npos) << overridden;
  EXPECT_NE(message_of("niccd+nr", {{"bogus", "1"}}).find("bogus"), std::string::npos);
}

// A Solver::Workspace made for one robot is refused for another with the same joint count (UR5
// and the Stanford Arm have 6), with a message; today's main solved with it.
TEST(Solver, AWorkspaceForAnotherRobotWithTheSameJointCountIsInvalidInput) {
  const Robot ur5 = builtin_robot("ur5");
  const Robot stanford = builtin_robot("stanford");
  ASSERT_EQ(ur5.dof(), stanford.dof());
  for (const char* chain : {"lm", "niccd", "nr+ccd"}) {
    const Solver solver = make_solver(chain);
    auto workspace = solver.make_workspace(stanford);
    SolveResult result;
    solver.solve(Objective(ur5, ur5.home()), ur5.nominal_configuration(), {}, *workspace, result);
    EXPECT_EQ(result.status, SolveStatus::kInvalidInput) << chain;
    EXPECT_NE(result.message.find("stanford"), std::string::npos) << result.message;
    EXPECT_NE(result.message.find("ur5"), std::string::npos) << result.message;
  }
}

TEST(Solver, DefaultsAreTheDocumentedOnes) {
  const SolverOptions options;
  EXPECT_EQ(options.tol_rot, 1e-9);
  EXPECT_FALSE(options.tol_pos);
  EXPECT_EQ(options.max_iterations, 100);
  EXPECT_FALSE(options.time_budget_ms);
  EXPECT_EQ(options.max_restarts, 100);
  EXPECT_EQ(options.random_seed, 1u);
  EXPECT_EQ(default_solver_chain(), "lm");
}

TEST(Solver, RandomMixedChainsAreSolvedWithRestartsAndAFallback) {
  // The chains on which a single NICCD seed succeeds about 2 times in 3 (tests/backends/niccd).
  // Restarts alone leave NICCD short on 6 of these 100 (it creeps along a flat valley of f near
  // some of their solutions, to within 1e-4…1 mm); NR as the fallback, or first, solves them all.
  std::mt19937_64 rng(7);
  const Solver solver = make_solver("niccd+nr");
  SolverOptions options;
  options.max_restarts = 50;
  options.max_iterations = 50;
  int solved = 0;
  std::string failures;
  for (int trial = 0; trial < 100; ++trial) {
    const Robot robot = test::random_chain(rng, {.min_dof = 6, .max_dof = 8, .limits = false});
    const Eigen::Matrix4d target =
        forward_kinematics(robot, test::random_configuration(robot, rng));
    const SolveResult result =
        solver.solve(Objective(robot, target), test::random_configuration(robot, rng), options);
    const bool ok = result.converged() && reached(robot, target, result, options);
    solved += ok;
    if (!ok) failures += "trial " + std::to_string(trial) + ": " + result.brief_report() + "\n";
  }
  EXPECT_GE(solved, 99) << failures;
}

TEST(Solver, LmWithRestartsSolvesRandomMixedChainsWithLimits) {
  // The default solver on random mixed chains (5–8 mixed joints, limits, nominal seed), at the
  // strict tolerance, with the restart count as the only bound, so the outcome is deterministic.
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
    const bool ok = result.converged() && reached(robot, target, result, options);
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
