// The IK objective f = RErr + λ·PErr (eq. 22): gradient, Hessian and residual Jacobian against
// central finite differences, and its lifetime rule: it refers to its robot, so it cannot be built
// from a temporary one.
#include "screwik/objective.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "core/finite_differences.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/paper_reference.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

constexpr double kPi = std::numbers::pi;

// Objective(load_robot("ur5"), target) would keep a pointer to a destroyed Robot.
static_assert(!std::is_constructible_v<Objective, Robot, const Eigen::Matrix4d&>);
static_assert(!std::is_constructible_v<Objective, Robot&&, const Eigen::Matrix4d&, double>);
static_assert(std::is_constructible_v<Objective, const Robot&, const Eigen::Matrix4d&>);
static_assert(std::is_constructible_v<Objective, Robot&, const Eigen::Matrix4d&, double>);
static_assert(!std::is_constructible_v<Objective, Robot, const Eigen::Isometry3d&>);
static_assert(!std::is_constructible_v<Objective, Robot&&, const Eigen::Isometry3d&, double>);
static_assert(std::is_constructible_v<Objective, const Robot&, const Eigen::Isometry3d&>);
static_assert(std::is_constructible_v<Objective, Robot&, const Eigen::Isometry3d&, double>);
// ‖analytic − finite difference‖ ≤ kTolerance · max(1, ‖analytic‖).
constexpr double kTolerance = 1e-6;

// Largest relative finite-difference errors seen for one robot.
struct FiniteDifferenceErrors {
  double gradient = 0.0;
  double hessian = 0.0;
  double residual_jacobian = 0.0;
};

constexpr GoalKind kGoalKinds[] = {GoalKind::kPose, GoalKind::kPosition, GoalKind::kOrientation,
                                   GoalKind::kAxis};

// Checks gradient, Hessian and residual Jacobian at `samples` random configurations and goals of
// `kind`.
FiniteDifferenceErrors check_derivatives(const Robot& robot, std::mt19937_64& rng, int samples,
                                         GoalKind kind = GoalKind::kPose) {
  const int n = robot.dof();
  Workspace ws(robot);
  Workspace probe(robot);
  Eigen::VectorXd g(n), g_probe(n), g_fd(n);
  Eigen::MatrixXd H(n, n), H_fd(n, n);
  ResidualJacobian J(12, n), J_fd(12, n);
  FiniteDifferenceErrors worst;
  for (int sample = 0; sample < samples; ++sample) {
    const Objective objective(robot, test::random_goal(kind, robot, rng, sample));
    const Eigen::VectorXd q = test::random_configuration(robot, rng);
    const auto value = [&](const Eigen::VectorXd& x) { return objective.value(x, probe); };
    const auto gradient = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
      objective.value_and_gradient(x, probe, g_probe);
      return g_probe;
    };
    const auto residual = [&](const Eigen::VectorXd& x) -> Vector12d {
      forward_kinematics(robot, x, probe);
      Vector12d r;
      objective.residual(probe, r);
      return r;
    };
    const double f = objective.value_gradient_hessian(q, ws, g, H);
    objective.residual_jacobian(ws, J);
    Vector12d r;
    objective.residual(ws, r);
    EXPECT_NEAR(r.squaredNorm(), f, 1e-13 * std::max(1.0, f)) << robot.name();
    for (int i = 0; i < n; ++i) {
      const double h = test::finite_difference_step(robot, i);
      g_fd[i] = test::central_difference(value, q, i, h);
      H_fd.col(i) = test::central_difference(gradient, q, i, h);
      J_fd.col(i) = test::central_difference(residual, q, i, h);
    }
    const double gradient_error = (g - g_fd).norm() / std::max(1.0, g.norm());
    const double hessian_error = (H - H_fd).norm() / std::max(1.0, H.norm());
    const double jacobian_error = (J - J_fd).norm() / std::max(1.0, J.norm());
    const char* goal = to_string(kind);
    EXPECT_LE(gradient_error, kTolerance)
        << robot.name() << " " << goal << " q = " << q.transpose();
    EXPECT_LE(hessian_error, kTolerance) << robot.name() << " " << goal << " q = " << q.transpose();
    EXPECT_LE(jacobian_error, kTolerance)
        << robot.name() << " " << goal << " q = " << q.transpose();
    EXPECT_EQ(H, H.transpose()) << robot.name();
    worst.gradient = std::max(worst.gradient, gradient_error);
    worst.hessian = std::max(worst.hessian, hessian_error);
    worst.residual_jacobian = std::max(worst.residual_jacobian, jacobian_error);
  }
  return worst;
}

void record(const std::string& robot, const FiniteDifferenceErrors& e) {
  char text[160];
  std::snprintf(text, sizeof text, "gradient %.2e hessian %.2e residual_jacobian %.2e", e.gradient,
                e.hessian, e.residual_jacobian);
  ::testing::Test::RecordProperty("max_relative_fd_error_" + robot, text);
}

TEST(Objective, DerivativesMatchFiniteDifferencesOnThePaperRobots) {
  std::mt19937_64 rng(41);
  for (const std::string& name : builtin_robot_names()) {
    record(name, check_derivatives(builtin_robot(name), rng, 1000));
  }
}

// Position-only, orientation-only and axis goals on the paper's revolute (3r, ur5, wam7r),
// prismatic (3p) and mixed (scara, stanford) robots.
TEST(Objective, DerivativesOfEveryGoalMatchFiniteDifferencesOnThePaperRobots) {
  std::mt19937_64 rng(43);
  for (const GoalKind kind : kGoalKinds) {
    for (const std::string& name : builtin_robot_names()) {
      record(name + "_" + to_string(kind), check_derivatives(builtin_robot(name), rng, 200, kind));
    }
  }
}

// Chains of 2–8 joints mixing revolute and prismatic ones, with consecutive parallel revolute and
// consecutive non-perpendicular prismatic joints (random_chain).
TEST(Objective, DerivativesMatchFiniteDifferencesOnRandomChains) {
  std::mt19937_64 rng(42);
  FiniteDifferenceErrors worst;
  int prismatic = 0, parallel_revolute = 0, consecutive_prismatic = 0;
  for (int chain = 0; chain < 250; ++chain) {
    const Robot robot = test::random_chain(rng);
    for (int i = 0; i < robot.dof(); ++i) {
      const Joint& j = robot.joint(i);
      prismatic += j.is_prismatic();
      if (i == 0) continue;
      const Joint& previous = robot.joint(i - 1);
      parallel_revolute += j.is_revolute() && previous.is_revolute() &&
                           std::abs(std::abs(j.omega.dot(previous.omega)) - 1.0) < 1e-12;
      consecutive_prismatic +=
          j.is_prismatic() && previous.is_prismatic() && std::abs(j.v.dot(previous.v)) > 1e-3;
    }
    FiniteDifferenceErrors e;
    for (const GoalKind kind : kGoalKinds) {
      const FiniteDifferenceErrors k = check_derivatives(robot, rng, 4, kind);
      e.gradient = std::max(e.gradient, k.gradient);
      e.hessian = std::max(e.hessian, k.hessian);
      e.residual_jacobian = std::max(e.residual_jacobian, k.residual_jacobian);
    }
    worst.gradient = std::max(worst.gradient, e.gradient);
    worst.hessian = std::max(worst.hessian, e.hessian);
    worst.residual_jacobian = std::max(worst.residual_jacobian, e.residual_jacobian);
  }
  EXPECT_GT(prismatic, 100);
  EXPECT_GT(parallel_revolute, 50);
  EXPECT_GT(consecutive_prismatic, 10);
  record("random_chains", worst);
}

TEST(Objective, ValueIsRotationErrorPlusLambdaTimesPositionError) {
  std::mt19937_64 rng(43);
  const Robot robot = builtin_robot("stanford");
  Workspace ws(robot);
  for (int sample = 0; sample < 100; ++sample) {
    const Eigen::Matrix4d target = test::random_target(robot, rng, sample);
    const Objective objective(robot, target, 0.37);
    const Eigen::Matrix4d& T =
        forward_kinematics(robot, test::random_configuration(robot, rng), ws);
    const Eigen::Matrix3d dR = T.topLeftCorner<3, 3>() - target.topLeftCorner<3, 3>();
    const Eigen::Vector3d dP = T.topRightCorner<3, 1>() - target.topRightCorner<3, 1>();
    const double rotation = (dR.transpose() * dR).trace();  // eq. 22, as written
    const double position = dP.dot(dP);
    EXPECT_NEAR(objective.rotation_error_sq(ws), rotation, 1e-14 * (1.0 + rotation));
    EXPECT_NEAR(objective.position_error_sq(ws), position, 1e-14 * (1.0 + position));
    EXPECT_NEAR(objective.value(ws), rotation + 0.37 * position, 1e-14 * (1.0 + position));
    const PoseError e = objective.pose_error(ws);  // eq. 77
    EXPECT_NEAR(e.rotation, std::sqrt(rotation), 1e-14);
    EXPECT_NEAR(e.position, std::sqrt(position), 1e-12);
  }
}

// Eq. 27: f = 0 exactly at a solution; here the float64 reference pose FK(Θ_goal).
TEST(Objective, ValueAndGradientVanishAtTheExactPaperGoal) {
  for (const test::PaperRobot& paper : test::paper_robots()) {
    if (!paper.has_goal) continue;
    const Robot robot = builtin_robot(paper.builtin_name);
    const Objective objective(robot, paper.T_goal_computed);
    Workspace ws(robot);
    Eigen::VectorXd g(robot.dof());
    const double f = objective.value_and_gradient(paper.theta_goal, ws, g);
    EXPECT_LT(f, 1e-20) << paper.paper_name;
    EXPECT_LT(g.norm(), 1e-9) << paper.paper_name;
    // The printed 4-decimal pose (projected onto SE(3)) already leaves f ≈ 1e-9.
    Eigen::Matrix4d printed_pose = paper.T_goal_printed;
    printed_pose.topLeftCorner<3, 3>() = project_to_so3(printed_pose.topLeftCorner<3, 3>());
    EXPECT_GT(Objective(robot, printed_pose).value(paper.theta_goal, ws), 1e-12)
        << paper.paper_name;
  }
}

TEST(Objective, DerivativesOfAJointRangeAreTheSliceOfTheFullOnes) {
  std::mt19937_64 rng(44);
  const Robot robot = builtin_robot("wam7r");
  const Objective objective(robot, test::random_target(robot, rng, 1));
  Workspace ws(robot);
  Eigen::VectorXd g(7), g_part(3);
  Eigen::MatrixXd H(7, 7), H_part(3, 3);
  objective.value_gradient_hessian(test::random_configuration(robot, rng), ws, g, H);
  objective.gradient(ws, g_part, 2);
  objective.hessian(ws, H_part, 2);
  EXPECT_EQ(g_part, g.segment(2, 3));
  EXPECT_EQ(H_part, H.block(2, 2, 3, 3));
}

TEST(Objective, RejectsTargetsOutsideSe3AndNonPositiveLambda) {
  const Robot robot = builtin_robot("ur5");
  Eigen::Matrix4d stretched = Eigen::Matrix4d::Identity();
  stretched.topLeftCorner<3, 3>() *= 1.001;
  EXPECT_THROW(Objective(robot, stretched), InputError);
  Eigen::Matrix4d reflected = Eigen::Matrix4d::Identity();
  reflected(0, 0) = -1.0;
  EXPECT_THROW(Objective(robot, reflected), InputError);
  Eigen::Matrix4d nan = Eigen::Matrix4d::Identity();
  nan(1, 3) = std::nan("");
  EXPECT_THROW(Objective(robot, nan), InputError);
  EXPECT_THROW(Objective(robot, Eigen::Matrix4d::Identity(), 0.0), InputError);
  EXPECT_THROW(Objective(robot, Eigen::Matrix4d::Identity(), -1.0), InputError);
  const Objective objective(robot, Eigen::Matrix4d::Identity());
  EXPECT_EQ(objective.lambda(), robot.default_lambda());
  EXPECT_EQ(objective.with_lambda(0.5).lambda(), 0.5);
  EXPECT_EQ(objective.with_lambda(0.5).target(), objective.target());
}

// A target given as an Eigen::Isometry3d is the same objective as its 4×4 matrix: same target,
// same λ (default or given), same value and gradient; a non-SE(3) one is refused alike.
TEST(Objective, IsometryTargetGivesTheSameObjectiveAsItsMatrix) {
  std::mt19937_64 rng(47);
  const Robot robot = builtin_robot("ur5");
  Workspace ws(robot);
  const Eigen::Matrix4d matrix = test::random_target(robot, rng, 0);
  const Eigen::Isometry3d isometry(matrix);
  const Objective from_matrix(robot, matrix);
  const Objective from_isometry(robot, isometry);
  EXPECT_EQ(from_isometry.target(), from_matrix.target());
  EXPECT_EQ(from_isometry.lambda(), from_matrix.lambda());
  EXPECT_EQ(Objective(robot, isometry, 0.37).lambda(), 0.37);
  const Eigen::VectorXd q = test::random_configuration(robot, rng);
  Eigen::VectorXd g_matrix(robot.dof()), g_isometry(robot.dof());
  EXPECT_EQ(from_isometry.value_and_gradient(q, ws, g_isometry),
            from_matrix.value_and_gradient(q, ws, g_matrix));
  EXPECT_EQ(g_isometry, g_matrix);
  Eigen::Isometry3d stretched = Eigen::Isometry3d::Identity();
  stretched.linear() *= 1.001;
  EXPECT_THROW(Objective(robot, stretched), InputError);
}

// Eq. 75's λ scales as 1/k² when lengths scale by k, so f (and the rotational part of the
// gradient) is the same in mm and in m.
TEST(Objective, ValueIsUnitInvariantWithTheDefaultLambda) {
  std::mt19937_64 rng(45);
  const double k = 1e-3;
  for (const std::string& name : builtin_robot_names()) {
    const Robot robot = builtin_robot(name);
    const Robot metres = robot.scaled(k, "m");
    Workspace ws(robot), ws_m(metres);
    Eigen::VectorXd g(robot.dof()), g_m(robot.dof());
    for (int sample = 0; sample < 100; ++sample) {
      Eigen::Matrix4d target = test::random_target(robot, rng, sample);
      Eigen::Matrix4d target_m = target;
      target_m.topRightCorner<3, 1>() *= k;
      const Eigen::VectorXd q = test::random_configuration(robot, rng);
      Eigen::VectorXd q_m = q;
      for (int i = 0; i < robot.dof(); ++i) {
        if (robot.joint(i).is_prismatic()) q_m[i] *= k;
      }
      const double f = Objective(robot, target).value_and_gradient(q, ws, g);
      const double f_m = Objective(metres, target_m).value_and_gradient(q_m, ws_m, g_m);
      EXPECT_NEAR(f_m, f, 1e-12 * std::max(1.0, f)) << name;
      for (int i = 0; i < robot.dof(); ++i) {
        // ∂f/∂d in m⁻¹ is 1/k times ∂f/∂d in mm⁻¹; angles are unchanged.
        const double expected = robot.joint(i).is_prismatic() ? g[i] / k : g[i];
        EXPECT_NEAR(g_m[i], expected, 1e-10 * std::max(1.0, std::abs(expected)))
            << name << " " << i;
      }
    }
  }
}

}  // namespace
}  // namespace screwik
