// The posture objective (SolverOptions::posture): on a redundant arm (the built-in 7R WAM, with
// Barrett's joint limits) it
// lowers Liégeois' joint-limit measure, or raises the manipulability, against the plain solve of
// the same targets, and every result still meets the goal's tolerances by FK; on a 6-joint arm
// with a pose goal there is no self-motion and it changes nothing. Restart-bound, never
// clock-bound.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/random_targets.hpp"
#include "screwik/registry.hpp"
#include "screwik/selection.hpp"
#include "screwik/solver.hpp"

namespace screwik {
namespace {

// The built-in WAM7R (continuous joints) with the limits Barrett publishes for the arm.
Robot limited_wam() {
  const Robot wam = builtin_robot("wam7r");
  std::vector<Joint> joints = wam.joints();
  const double limits[7][2] = {{-2.6, 2.6},   {-2.0, 2.0}, {-2.8, 2.8}, {-0.9, 3.1},
                               {-4.76, 1.24}, {-1.6, 1.6}, {-3.0, 3.0}};
  for (int i = 0; i < 7; ++i)
    joints[static_cast<std::size_t>(i)].with_limits(limits[i][0], limits[i][1]);
  return Robot("wam7r-limited", std::move(joints), wam.home(), wam.length_unit());
}

SolverOptions plain_options() {
  SolverOptions options;
  options.time_budget_ms = std::numeric_limits<double>::infinity();
  options.max_restarts = 20;
  return options;
}

// Liégeois' measure, written out: (1/n) Σ ((θ_i − mid_i)/range_i)².
double liegeois(const Robot& robot, const Eigen::VectorXd& q) {
  double sum = 0.0;
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    const double range = joint.upper - joint.lower;
    const double offset = q[i] - 0.5 * (joint.lower + joint.upper);
    sum += offset * offset / (range * range);
  }
  return sum / robot.dof();
}

struct Costs {
  double plain = 0.0, posture = 0.0;
  int steps = 0;
};

// Solves 40 random reachable targets from random seeds plainly and with `kind`, checks that every
// posture result meets the tolerances by FK whenever the plain one converged, and returns the mean
// of `measure` over both.
template <class Measure>
Costs compare(const Robot& robot, PostureKind kind, Measure measure) {
  const Solver solver = make_solver("lm");
  SolverOptions posture = plain_options();
  posture.posture.kind = kind;
  const std::vector<Target> targets = random_targets(robot, 40, 7, InitialGuess::kRandom);
  const double tol_pos = posture.position_tolerance(robot);
  Costs costs;
  int solved = 0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const Objective objective(robot, targets[k].pose);
    const SolveResult plain = solver.solve(objective, *targets[k].seed, plain_options());
    const SolveResult improved = solver.solve(objective, *targets[k].seed, posture);
    if (!plain.converged()) continue;
    ++solved;
    EXPECT_TRUE(improved.converged()) << "target " << k << ": " << improved.message;
    if (!improved.converged()) continue;
    const PoseError error = pose_error(forward_kinematics(robot, improved.q), targets[k].pose);
    EXPECT_LE(error.rotation, posture.tol_rot) << "target " << k;
    EXPECT_LE(error.position, tol_pos) << "target " << k;
    EXPECT_TRUE(robot.within_limits(improved.q, 1e-12)) << "target " << k;
    // Steps are kept only when they improve the measure: never worse than the plain solve.
    const double sign = kind == PostureKind::kManipulability ? 1.0 : -1.0;
    EXPECT_GE(sign * measure(improved.q), sign * measure(plain.q) - 1e-15) << "target " << k;
    costs.plain += measure(plain.q);
    costs.posture += measure(improved.q);
    costs.steps += improved.posture_steps;
  }
  EXPECT_GE(solved, 35);
  costs.plain /= solved;
  costs.posture /= solved;
  return costs;
}

TEST(Posture, PreferredConfigurationLowersLiegeoisMeasureWithinTolerance) {
  const Robot robot = limited_wam();
  ASSERT_EQ(robot.dof(), 7);
  const Costs costs = compare(robot, PostureKind::kPreferred,
                              [&](const Eigen::VectorXd& q) { return liegeois(robot, q); });
  EXPECT_GT(costs.steps, 0);
  EXPECT_LT(costs.posture, 0.9 * costs.plain) << costs.plain << " -> " << costs.posture;
}

TEST(Posture, ManipulabilityIncreasesWithinTolerance) {
  const Robot robot = limited_wam();
  Workspace kinematics(robot);
  const Costs costs = compare(robot, PostureKind::kManipulability, [&](const Eigen::VectorXd& q) {
    return jacobian_measures(robot, q, kinematics).manipulability;
  });
  EXPECT_GT(costs.steps, 0);
  EXPECT_GT(costs.posture, 1.05 * costs.plain) << costs.plain << " -> " << costs.posture;
}

TEST(Posture, ChangesNothingWithoutSelfMotion) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  SolverOptions posture = plain_options();
  posture.posture.kind = PostureKind::kPreferred;
  for (const Target& target : random_targets(robot, 10, 3, InitialGuess::kRandom)) {
    const Objective objective(robot, target.pose);
    const SolveResult plain = solver.solve(objective, *target.seed, plain_options());
    const SolveResult improved = solver.solve(objective, *target.seed, posture);
    EXPECT_EQ(improved.posture_steps, 0);
    EXPECT_EQ(improved.q, plain.q);
  }
}

// The analytic gradient of each cost (the manipulability's by Lie brackets) against five-point
// differences of cost(), whose manipulability is jacobian_measures' eigenvalues, on every built-in
// robot (3 to 7 joints, prismatic ones among them) and the limited WAM. Differences
// of 1e-6 are too noisy for this check: on the Stanford arm they stray by 6e-4 of the gradient,
// and shrink with the step as noise does; with 1e-3 the worst seen is 3e-6.
TEST(Posture, CostGradientsMatchFivePointDifferences) {
  std::vector<Robot> robots;
  for (const char* name : {"3r", "3p", "scara", "stanford", "ur5", "wam7r"}) {
    robots.push_back(builtin_robot(name));
  }
  robots.push_back(limited_wam());
  std::mt19937_64 random(11);
  for (const Robot& robot : robots) {
    PostureWorkspace posture(robot);
    posture.prepare(robot, PostureOptions{});
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd q = robot.nominal_configuration();
      for (int i = 0; i < robot.dof(); ++i) {
        const double reach = robot.joint(i).is_revolute() ? 1.5 : 0.2 * robot.length_scale();
        q[i] += std::uniform_real_distribution<double>(-reach, reach)(random);
      }
      for (const PostureKind kind : {PostureKind::kPreferred, PostureKind::kManipulability}) {
        const Eigen::VectorXd analytic = posture.cost_gradient(robot, kind, q);
        Eigen::VectorXd numeric(robot.dof());
        for (int i = 0; i < robot.dof(); ++i) {
          const double h = robot.joint(i).is_revolute() ? 1e-3 : 1e-3 * robot.length_scale();
          const auto cost_at = [&](double steps) {
            Eigen::VectorXd probe = q;
            probe[i] += steps * h;
            return posture.cost(robot, kind, probe);
          };
          numeric[i] = (8.0 * (cost_at(1) - cost_at(-1)) - (cost_at(2) - cost_at(-2))) / (12.0 * h);
        }
        const double scale = std::abs(posture.cost(robot, kind, q)) + numeric.cwiseAbs().maxCoeff();
        EXPECT_LE((analytic - numeric).cwiseAbs().maxCoeff(), 2e-5 * scale)
            << robot.name() << " " << to_string(kind) << " trial " << trial << "\nanalytic "
            << analytic.transpose() << "\nnumeric  " << numeric.transpose();
      }
    }
  }
}

TEST(Posture, KindsHaveTheirNames) {
  const std::vector<std::string> expected = {"none", "preferred", "manipulability"};
  EXPECT_EQ(posture_kind_names(), expected);
  for (const std::string& name : expected) {
    EXPECT_EQ(to_string(*parse_posture_kind(name)), name);
  }
  EXPECT_FALSE(parse_posture_kind("upright").has_value());
}

TEST(Posture, OptionsThatDoNotFitTheRobotAreInvalidInput) {
  const Robot robot = limited_wam();
  const Solver solver = make_solver("lm");
  SolverOptions options = plain_options();
  options.posture.kind = PostureKind::kPreferred;
  options.posture.weights = Eigen::VectorXd::Ones(3);
  const Objective objective(robot, forward_kinematics(robot, robot.nominal_configuration()));
  SolveResult result = solver.solve(objective, robot.nominal_configuration(), options);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("option 'posture.weights': 3 values"), std::string::npos)
      << result.message;
  options.posture.weights = Eigen::VectorXd::Ones(7);
  options.posture.weights[2] = -1.0;
  result = solver.solve(objective, robot.nominal_configuration(), options);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("option 'posture.weights' value 3"), std::string::npos)
      << result.message;
}

}  // namespace
}  // namespace screwik
