// What the "lm" backend promises beyond the shared checks (conformance and native suites): the
// Gauss–Newton convergence rate near a solution, solutions on a joint limit, quick and honest
// failure, and settings validation. Every result is judged by screwik's FK of the returned Θ.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "screwik/backends.hpp"
#include "screwik/backends/native.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/random_robots.hpp"
#include "support/solve_checks.hpp"

namespace screwik {
namespace {

// At a reachable target f has a zero residual, so Gauss–Newton converges quadratically: from
// 0.05 rad away the strict tolerance (1e-9) takes a handful of iterations, where a linearly
// convergent method (gradient descent, CCD) needs dozens. Observed: 3–5 on UR5 and WAM7R.
TEST(LevenbergMarquardt, ConvergesQuadraticallyNearASolution) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (const char* name : {"ur5", "wam7r"}) {
    const Robot robot = builtin_robot(name);
    const auto backend = make_backend("lm");
    for (int k = 0; k < 20; ++k) {
      const Eigen::VectorXd goal = test::random_configuration(robot, rng);
      Eigen::VectorXd seed = goal;
      for (Eigen::Index i = 0; i < seed.size(); ++i) seed[i] += noise(rng);
      const Objective objective(robot, forward_kinematics(robot, goal));
      RunOptions options;  // strict: 1e-9, 1e-9·L
      const SolveResult result = backend->solve(objective, seed, options);
      ASSERT_TRUE(test::reaches(objective, result, options))
          << name << ": " << result.brief_report();
      EXPECT_LE(result.iterations, 6) << name << " target " << k;
    }
  }
}

// Joints pushed against a limit leave the step (active set), so a solution with a joint on its
// limit is still reached at the strict tolerance, from seeds on the other side of the range.
TEST(LevenbergMarquardt, ReachesSolutionsOnAJointLimit) {
  const Robot ur5 = builtin_robot("ur5");
  std::vector<Joint> joints = ur5.joints();
  for (Joint& joint : joints) joint.with_limits(-2.0, 2.0);
  const Robot robot("ur5-limited", joints, ur5.home(), ur5.length_unit());
  const auto backend = make_backend("lm");
  std::mt19937_64 rng(5);
  int reached = 0;
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd goal = test::random_configuration(robot, rng);
    const int on_limit = k % robot.dof();
    goal[on_limit] = 2.0;
    const Objective objective(robot, forward_kinematics(robot, goal));
    Eigen::VectorXd seed = goal;
    seed[on_limit] = 1.0;
    RunOptions options;
    const SolveResult result = backend->solve(objective, seed, options);
    EXPECT_TRUE(robot.within_limits(result.q));
    EXPECT_EQ(result.converged(), test::reaches(objective, result, options));
    reached += result.converged();
  }
  // Observed: 20 of 20. A joint moved 1 rad may also land in another IK branch; allow a few.
  EXPECT_GE(reached, 17);
}

// An unreachable target: lm returns its best pose with local_minimum, long before the iteration
// limit, which is what keeps the Solver's restarts cheap. Observed: 13 iterations.
TEST(LevenbergMarquardt, GivesUpQuicklyAndHonestlyOnAnUnreachableTarget) {
  const Robot robot = builtin_robot("ur5");
  Eigen::Matrix4d far = robot.home();
  far.topRightCorner<3, 1>() = Eigen::Vector3d(5000, 0, 0);
  RunOptions options = test::standard_options(1000);
  const SolveResult result =
      make_backend("lm")->solve(Objective(robot, far), robot.nominal_configuration(), options);
  EXPECT_EQ(result.status, SolveStatus::kLocalMinimum) << result.brief_report();
  EXPECT_LT(result.iterations, 100);
  // The arm stretched towards the target: its reach is about 1 m.
  EXPECT_LT(result.err_pos, 5000 - 800);
}

TEST(LevenbergMarquardt, RunsToTheIterationLimitWhenBothTolerancesAreZero) {
  const Robot robot = builtin_robot("ur5");
  Eigen::Matrix4d far = robot.home();
  far.topRightCorner<3, 1>() = Eigen::Vector3d(5000, 0, 0);
  RunOptions options;
  options.tol_rot = 0.0;
  options.tol_pos = 0.0;
  options.max_iterations = 300;
  const SolveResult result =
      make_backend("lm")->solve(Objective(robot, far), robot.nominal_configuration(), options);
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.brief_report();
  EXPECT_EQ(result.iterations, 300);

  // From the exact solution f = 0 and JᵀJ may be singular: the solve stays there, finite.
  const Eigen::VectorXd goal = robot.nominal_configuration().array() + 0.3;
  const SolveResult at_goal =
      make_backend("lm")->solve(Objective(robot, forward_kinematics(robot, goal)), goal, options);
  EXPECT_EQ(at_goal.status, SolveStatus::kIterationLimit) << at_goal.brief_report();
  ASSERT_TRUE(at_goal.q.allFinite());
  EXPECT_LT(at_goal.err_rot, 1e-12);
  EXPECT_LT(at_goal.err_pos, 1e-9);
}

// lm is a descent method: a trial step that does not lower f is rejected and Θ kept, so f never
// rises along the trace, and each entry says which of the two happened.
TEST(LevenbergMarquardt, TraceIsMonotoneAndTellsAcceptedFromRejectedSteps) {
  const Robot robot = builtin_robot("ur5");
  std::mt19937_64 rng(3);
  int rejected = 0;
  for (int k = 0; k < 20; ++k) {
    const Objective objective(robot,
                              forward_kinematics(robot, test::random_configuration(robot, rng)));
    RunOptions options;
    options.record_trace = true;
    const SolveResult result =
        make_backend("lm")->solve(objective, test::random_configuration(robot, rng), options);
    ASSERT_EQ(result.trace.size(), static_cast<std::size_t>(result.iterations) + 1);
    for (std::size_t i = 1; i < result.trace.size(); ++i) {
      const TraceEntry& before = result.trace[i - 1];
      const TraceEntry& entry = result.trace[i];
      if (entry.step == steps::kRejected) {
        EXPECT_EQ(entry.f, before.f);
        ++rejected;
      } else {
        EXPECT_EQ(entry.step, steps::kDampedGaussNewton);
        EXPECT_LT(entry.f, before.f);
      }
    }
  }
  EXPECT_GT(rejected, 0);  // random seeds on UR5 always meet some: the test sees both kinds
}

TEST(LevenbergMarquardt, RejectsMalformedOptions) {
  EXPECT_NO_THROW(make_backend("lm", BackendSettings{{"initial_damping", "0.1"},
                                                     {"stall_iterations", "0"},
                                                     {"stall_decrease", "0.05"},
                                                     {"max_damping", "1e12"}}));
  for (const BackendSettings& bad : std::vector<BackendSettings>{{{"initial_damping", "0"}},
                                                                 {{"initial_damping", "fast"}},
                                                                 {{"stall_iterations", "-1"}},
                                                                 {{"stall_iterations", "1e99"}},
                                                                 {{"stall_decrease", "1"}},
                                                                 {{"max_damping", "1e-4"}}}) {
    EXPECT_THROW(make_backend("lm", bad), InputError) << bad.begin()->first;
  }
  try {
    make_backend("lm", LevenbergMarquardtOptions{.stall_iterations = -2});
    FAIL() << "accepted stall_iterations = -2";
  } catch (const InputError& error) {  // names the backend and the field
    EXPECT_NE(std::string(error.what()).find("'lm'"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("'stall_iterations'"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace screwik
