// The objective seen from one joint (eqs. 28–37) and the single-joint updates (eqs. 54–55, with
// the corrections of docs/errata.md) against the objective itself, finite differences and dense
// 1-D scans; and the prefix/suffix split they stand on.
#include "joint_decomposition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "coordinate_descent.hpp"
#include "core/finite_differences.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/random_robots.hpp"

namespace screwik::native {
namespace {

constexpr double kPi = std::numbers::pi;
// ‖analytic − finite difference‖ ≤ kTolerance · max(1, ‖analytic‖).
constexpr double kTolerance = 1e-6;

std::vector<Robot> paper_and_random_robots(int random, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Robot> robots;
  for (const std::string& name : builtin_robot_names()) robots.push_back(builtin_robot(name));
  for (int k = 0; k < random; ++k) robots.push_back(test::random_chain(rng));
  return robots;
}

// prefix[i] e^{[S_i]θ_i} suffix[i] = T for every i: the split of eqs. 28–32.
TEST(JointDecomposition, PrefixJointAndSuffixComposeToThePose) {
  std::mt19937_64 rng(34);
  for (const Robot& robot : paper_and_random_robots(50, 35)) {
    Workspace ws(robot);
    std::vector<Eigen::Matrix4d> suffix(static_cast<std::size_t>(robot.dof()));
    const Eigen::Matrix4d T = forward_kinematics(robot, test::random_configuration(robot, rng), ws);
    compute_suffixes(robot, ws, suffix);
    for (int i = 0; i < robot.dof(); ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const Eigen::Matrix4d composed = ws.prefix[k] * ws.joint_transforms[k] * suffix[k];
      EXPECT_LE((composed - T).norm(), 1e-12 * robot.length_scale()) << robot.name() << " " << i;
    }
  }
}

// ∂f/∂θ_i by eq. 33.
double eq33(const JointCoefficients& c, double theta) {
  return c.r1 * std::cos(theta) - c.r2 * std::sin(theta) + c.r3 * theta + c.r4;
}

TEST(JointDecomposition, JointDecompositionReproducesValueAndGradient) {
  std::mt19937_64 rng(46);
  std::vector<Robot> robots;
  for (const std::string& name : builtin_robot_names()) robots.push_back(builtin_robot(name));
  for (int k = 0; k < 50; ++k) robots.push_back(test::random_chain(rng));
  for (const Robot& robot : robots) {
    Workspace ws(robot);
    std::vector<Eigen::Matrix4d> suffix(static_cast<std::size_t>(robot.dof()));
    Eigen::VectorXd g(robot.dof());
    for (int sample = 0; sample < 20; ++sample) {
      const Objective objective(robot, test::random_target(robot, rng, sample));
      const Eigen::VectorXd q = test::random_configuration(robot, rng);
      const double f = objective.value_and_gradient(q, ws, g);
      compute_suffixes(robot, ws, suffix);
      for (int i = 0; i < robot.dof(); ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        const JointFrame frame = joint_frame(objective, ws.prefix[k], suffix[k]);
        EXPECT_NEAR(joint_value(objective, i, frame, q[i]), f, 1e-12 * std::max(1.0, f))
            << robot.name() << " joint " << i + 1;  // eq. 28 = eq. 22
        const JointCoefficients c = joint_coefficients(objective, i, frame);
        const double scale =
            std::abs(c.r1) + std::abs(c.r2) + std::abs(c.r3 * q[i]) + std::abs(c.r4);
        EXPECT_NEAR(eq33(c, q[i]), g[i], 1e-10 * std::max(1.0, scale))
            << robot.name() << " joint " << i + 1;
        if (robot.joint(i).is_revolute()) {
          EXPECT_EQ(c.r3, 0.0);
          EXPECT_EQ(c.r4, 0.0);
        } else {
          EXPECT_EQ(c.r1, 0.0);
          EXPECT_EQ(c.r2, 0.0);
          // Eq. 41: r3 = 2λ‖v‖², with v unit to rounding. A normalised 3-vector has
          // |‖v‖² − 1| ≤ 5ε (normalisation and the sum of squares), the products add 2ε: a bound
          // from the error analysis, not from one compiler's last bits.
          constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
          EXPECT_NEAR(c.r3, 2.0 * objective.lambda(), 2.0 * objective.lambda() * 8 * kEpsilon);
        }
      }
    }
  }
}

// Every goal (position, orientation, axis) keeps the one-joint form: eq. 28 with the goal's A, B
// and weight equals the general objective with joint i moved anywhere, and eq. 33 its gradient.
TEST(JointDecomposition, EveryGoalKeepsTheOneJointFormOfTheGeneralObjective) {
  std::mt19937_64 rng(146);
  int prismatic_orientation = 0;
  for (const Robot& robot : paper_and_random_robots(30, 147)) {
    Workspace ws(robot), probe(robot);
    std::vector<Eigen::Matrix4d> suffix(static_cast<std::size_t>(robot.dof()));
    Eigen::VectorXd g(robot.dof());
    for (const GoalKind kind : {GoalKind::kPosition, GoalKind::kOrientation, GoalKind::kAxis}) {
      for (int sample = 0; sample < 6; ++sample) {
        const Objective objective(robot, test::random_goal(kind, robot, rng, sample));
        const Eigen::VectorXd q = test::random_configuration(robot, rng);
        const double f = objective.value_and_gradient(q, ws, g);
        compute_suffixes(robot, ws, suffix);
        for (int i = 0; i < robot.dof(); ++i) {
          const std::size_t k = static_cast<std::size_t>(i);
          const JointFrame frame = joint_frame(objective, ws.prefix[k], suffix[k]);
          const JointCoefficients c = joint_coefficients(objective, i, frame);
          const double scale =
              std::abs(c.r1) + std::abs(c.r2) + std::abs(c.r3 * q[i]) + std::abs(c.r4);
          // Rounding scales with the terms that cancel: the coefficients and f itself (a
          // position goal's f is in squared length units, ~1e6 for a robot in mm).
          EXPECT_NEAR(eq33(c, q[i]), g[i], 1e-10 * std::max({1.0, scale, f, g.norm()}))
              << robot.name() << " " << to_string(kind) << " joint " << i + 1;
          for (const double offset : {0.0, 0.7, -2.1, 3.0}) {
            const double step =
                robot.joint(i).is_revolute() ? offset : offset * 0.1 * robot.length_scale();
            Eigen::VectorXd moved = q;
            moved[i] += step;
            const double expected = objective.value(moved, probe);
            EXPECT_NEAR(joint_value(objective, i, frame, moved[i]), expected,
                        1e-11 * std::max(1.0, expected))
                << robot.name() << " " << to_string(kind) << " joint " << i + 1;
          }
          if (robot.joint(i).is_prismatic()) {
            EXPECT_EQ(c.r1, 0.0);
            EXPECT_EQ(c.r2, 0.0);
            EXPECT_NEAR(c.r3, 2.0 * objective.position_weight(),
                        1e-15 * objective.position_weight());
            if (kind == GoalKind::kOrientation) {
              ++prismatic_orientation;
              EXPECT_EQ(c.r3, 0.0);
              EXPECT_EQ(c.r4, 0.0);
              EXPECT_EQ(minimize_prismatic(c, robot.joint(i), q[i]), q[i]);
            }
          }
        }
      }
    }
  }
  EXPECT_GT(prismatic_orientation, 20);
}

// Eq. 55: along a revolute joint f = C + r1 sin θ + r2 cos θ, minimised at atan2(−r1, −r2), where
// f'' = ρ = √(r1² + r2²) (docs/errata.md 3). Compared with a dense scan of eq. 28 over a full turn.
TEST(JointDecomposition, RevoluteUpdateEq55IsTheGlobalMinimiserAlongTheJoint) {
  std::mt19937_64 rng(47);
  constexpr int kScan = 1024, kFine = 32;
  int checked = 0;
  for (const char* name : {"3r", "scara", "ur5", "stanford", "wam7r"}) {
    const Robot robot = builtin_robot(name);
    Workspace ws(robot);
    std::vector<Eigen::Matrix4d> suffix(static_cast<std::size_t>(robot.dof()));
    for (int sample = 0; sample < 30; ++sample) {
      const Objective objective(robot, test::random_target(robot, rng, sample));
      forward_kinematics(robot, test::random_configuration(robot, rng), ws);
      compute_suffixes(robot, ws, suffix);
      for (int i = 0; i < robot.dof(); ++i) {
        if (!robot.joint(i).is_revolute()) continue;
        const std::size_t k = static_cast<std::size_t>(i);
        const JointFrame frame = joint_frame(objective, ws.prefix[k], suffix[k]);
        const JointCoefficients c = joint_coefficients(objective, i, frame);
        const double rho = std::hypot(c.r1, c.r2);
        const double best = std::atan2(-c.r1, -c.r2);
        const double f_best = joint_value(objective, i, frame, best);
        // A coarse scan over the full turn, then a fine one around its best point.
        const double step = 2 * kPi / kScan;
        double scan_min = joint_value(objective, i, frame, -kPi);
        double scan_best = -kPi;
        for (int s = 1; s < kScan; ++s) {
          const double theta = -kPi + step * s;
          const double f = joint_value(objective, i, frame, theta);
          if (f < scan_min) {
            scan_min = f;
            scan_best = theta;
          }
        }
        for (int s = -kFine; s <= kFine; ++s) {
          scan_min =
              std::min(scan_min, joint_value(objective, i, frame, scan_best + step * s / kFine));
        }
        EXPECT_LE(f_best, scan_min + 1e-12 * (1.0 + f_best)) << name << " joint " << i + 1;
        EXPECT_NEAR(eq33(c, best), 0.0, 1e-12 * (1.0 + rho)) << name << " joint " << i + 1;
        const double h = 1e-3;
        const double curvature = (joint_value(objective, i, frame, best + h) - 2.0 * f_best +
                                  joint_value(objective, i, frame, best - h)) /
                                 (h * h);
        EXPECT_NEAR(curvature, rho, 1e-5 * std::max(1.0, rho)) << name << " joint " << i + 1;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 500);
}

// Along a prismatic joint f(θ) = f(θ*) + λ(θ − θ*)² with θ* = (P_t − P_a)ᵀv (docs/errata.md 2): the
// update is the exact minimiser. The printed eq. 54, λ(P_t − P_a)ᵀv, is not.
TEST(JointDecomposition, PrismaticUpdateIsTheExactMinimiserAndPrintedEq54IsNot) {
  std::mt19937_64 rng(48);
  std::uniform_real_distribution<double> offset(-300.0, 300.0);
  int checked = 0, printed_misses = 0;
  for (const char* name : {"scara", "3p", "stanford"}) {
    const Robot robot = builtin_robot(name);
    Workspace ws(robot);
    std::vector<Eigen::Matrix4d> suffix(static_cast<std::size_t>(robot.dof()));
    for (int sample = 0; sample < 50; ++sample) {
      const Objective objective(robot, test::random_target(robot, rng, sample));
      forward_kinematics(robot, test::random_configuration(robot, rng), ws);
      compute_suffixes(robot, ws, suffix);
      for (int i = 0; i < robot.dof(); ++i) {
        const Joint& joint = robot.joint(i);
        if (!joint.is_prismatic()) continue;
        const std::size_t k = static_cast<std::size_t>(i);
        const JointFrame frame = joint_frame(objective, ws.prefix[k], suffix[k]);
        const double best = (frame.P_t - frame.P_a).dot(joint.v);
        const double f_best = joint_value(objective, i, frame, best);
        for (int s = 0; s < 20; ++s) {
          const double theta = best + offset(rng);
          const double rise = objective.lambda() * (theta - best) * (theta - best);
          EXPECT_NEAR(joint_value(objective, i, frame, theta) - f_best, rise,
                      1e-10 * std::max(1.0, f_best + rise))
              << name << " joint " << i + 1;
        }
        const double printed = objective.lambda() * (frame.P_t - frame.P_a).dot(joint.v);
        printed_misses += std::abs(printed - best) > 1.0;  // more than 1 mm from the minimiser
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(printed_misses, 0.9 * checked);
}

// docs/errata.md 1: eq. 38 as printed, 2(θ + λ(P_a − P_t)ᵀv), lacks λ on θ; the corrected
// 2λ(θ + (P_a − P_t)ᵀv) agrees with finite differences at the paper's λ ≈ 2e-6 mm⁻².
TEST(JointDecomposition, CorrectedPrismaticGradientMatchesFiniteDifferencesAndPrintedEq38DoesNot) {
  std::mt19937_64 rng(49);
  int checked = 0, printed_fails = 0;
  for (const char* name : {"scara", "3p", "stanford"}) {
    const Robot robot = builtin_robot(name);
    Workspace ws(robot), probe(robot);
    std::vector<Eigen::Matrix4d> suffix(static_cast<std::size_t>(robot.dof()));
    for (int sample = 0; sample < 50; ++sample) {
      const Objective objective(robot, test::random_target(robot, rng, sample));
      const auto value = [&](const Eigen::VectorXd& x) { return objective.value(x, probe); };
      const Eigen::VectorXd q = test::random_configuration(robot, rng);
      forward_kinematics(robot, q, ws);
      compute_suffixes(robot, ws, suffix);
      for (int i = 0; i < robot.dof(); ++i) {
        const Joint& joint = robot.joint(i);
        if (!joint.is_prismatic()) continue;
        const std::size_t k = static_cast<std::size_t>(i);
        const JointFrame frame = joint_frame(objective, ws.prefix[k], suffix[k]);
        const double lambda = objective.lambda();
        const double fd =
            test::central_difference(value, q, i, test::finite_difference_step(robot, i));
        const double corrected = 2.0 * lambda * (q[i] + (frame.P_a - frame.P_t).dot(joint.v));
        const double printed = 2.0 * (q[i] + lambda * (frame.P_a - frame.P_t).dot(joint.v));
        const double bound = kTolerance * std::max(1.0, std::abs(fd));
        EXPECT_NEAR(corrected, fd, bound) << name << " joint " << i + 1;
        printed_fails += std::abs(printed - fd) > bound;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 200);
  EXPECT_GT(printed_fails, 0.99 * checked);
}

}  // namespace
}  // namespace screwik::native
