// Bounded and weighted goals (goal.hpp, objective.hpp): the log-map error against poses built from
// a known tool-frame offset, the objective against its definition computed with Eigen's
// AngleAxis (not log_so3), the component test, the factories' checks, and the gradient and
// residual Jacobian against central finite differences (with SO(3)'s right Jacobian inverse).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "core/finite_differences.hpp"
#include "screwik/error.hpp"
#include "screwik/goal.hpp"
#include "screwik/lie_group.hpp"
#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/verification.hpp"
#include "support/input_error_checks.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

constexpr double kFree = std::numeric_limits<double>::infinity();

Vector6d six(double x, double y, double z, double rx, double ry, double rz) {
  Vector6d v;
  v << x, y, z, rx, ry, rz;
  return v;
}

Eigen::Matrix4d transform(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = p;
  return T;
}

// The rotation vector of R by Eigen's AngleAxis: independent of log_so3.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd turn(R);
  return turn.angle() * turn.axis();
}

// e of log_pose_error from its definition, with AngleAxis.
Vector6d definition_error(const Goal& goal, const Eigen::Matrix4d& T) {
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>(), R_e = goal.rotation();
  const Eigen::Vector3d dp = T.topRightCorner<3, 1>() - goal.position();
  if (goal.error_frame() == ErrorFrame::kTool) {
    return (Vector6d() << R_e.transpose() * dp, rotation_vector(R_e.transpose() * R)).finished();
  }
  return (Vector6d() << dp, rotation_vector(R * R_e.transpose())).finished();
}

// f = Σ w_k s_k max(0, |e_k| − b_k)², s = (λ, λ, λ, 1, 1, 1).
double definition_value(const Goal& goal, double lambda, const Eigen::Matrix4d& T) {
  const Vector6d e = definition_error(goal, T);
  double f = 0.0;
  for (int k = 0; k < 6; ++k) {
    if (goal.weights()[k] == 0.0) continue;
    const double excess = std::max(0.0, std::abs(e[k]) - goal.bounds()[k]);
    f += goal.weights()[k] * (k < 3 ? lambda : 1.0) * excess * excess;
  }
  return f;
}

using test::expect_input_error;

TEST(LogGoal, ErrorOfAKnownToolFrameOffsetInBothFrames) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d R_e = exp_so3(test::random_unit_vector(rng), 0.1 * trial);
    const Eigen::Vector3d P_e = test::random_unit_vector(rng) * 300.0;
    const Eigen::Vector3d offset = test::random_unit_vector(rng) * 7.0;
    const Eigen::Vector3d turn = test::random_unit_vector(rng) * (0.05 * trial);
    // The tool at the goal moved by `offset` and turned by `turn`, both in the goal's frame.
    const Eigen::Matrix4d goal = transform(R_e, P_e);
    const Eigen::Matrix4d pose = goal * transform(exp_so3(turn), offset);
    const Vector6d tool = log_pose_error(pose, goal, ErrorFrame::kTool);
    const Vector6d base = log_pose_error(pose, goal, ErrorFrame::kBase);
    EXPECT_LT((tool.head<3>() - offset).norm(), 1e-12) << trial;
    EXPECT_LT((tool.tail<3>() - turn).norm(), 1e-12) << trial;
    EXPECT_LT((base.head<3>() - R_e * offset).norm(), 1e-12) << trial;
    EXPECT_LT((base.tail<3>() - R_e * turn).norm(), 1e-12) << trial;
  }
}

TEST(LogGoal, ObjectiveIsItsDefinitionAndItsResidualSquared) {
  std::mt19937_64 rng(7);
  for (const GoalKind kind : {GoalKind::kBounded, GoalKind::kWeighted}) {
    for (const std::string& name : builtin_robot_names()) {
      const Robot robot = builtin_robot(name);
      Workspace ws(robot);
      for (int sample = 0; sample < 100; ++sample) {
        const Objective objective(robot, test::random_goal(kind, robot, rng, sample));
        const Eigen::Matrix4d& T =
            forward_kinematics(robot, test::random_configuration(robot, rng), ws);
        if (rotation_vector(objective.goal().rotation().transpose() * T.topLeftCorner<3, 3>())
                .norm() > 3.0) {
          continue;  // near π the two rotation vectors may be each other's negative
        }
        const double expected = definition_value(objective.goal(), objective.lambda(), T);
        const double f = objective.value(ws);
        EXPECT_NEAR(f, expected, 1e-10 * std::max(1.0, expected)) << name << " " << sample;
        Vector12d r;
        objective.residual(ws, r);
        EXPECT_NEAR(r.squaredNorm(), f, 1e-12 * std::max(1.0, f));
        EXPECT_EQ(r.segment<6>(3), Vector6d::Zero());
        EXPECT_NEAR(
            objective.rotation_error_sq(ws) + objective.lambda() * objective.position_error_sq(ws),
            f, 1e-12 * std::max(1.0, f));
      }
    }
  }
}

// A weighted goal of weights 1 and the pose goal: different objectives (θ² against 4(1 − cos θ))
// with the same zero set, so a reachable target's solutions are shared.
TEST(LogGoal, UnitWeightsAndThePoseGoalVanishTogether) {
  std::mt19937_64 rng(11);
  const Robot robot = builtin_robot("ur5");
  Workspace ws(robot);
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::VectorXd q = test::random_configuration(robot, rng);
    const Eigen::Matrix4d T = forward_kinematics(robot, q, ws);
    const Objective pose(robot, T);
    const Objective weighted(robot, Goal::weighted(T, Vector6d::Ones()));
    EXPECT_LT(weighted.value(q, ws), 1e-20);
    EXPECT_LT(pose.value(q, ws), 1e-20);
    // Off the solution, near θ = 0: 4(1 − cos θ) ≈ 2θ², so f_pose ≈ 2 RErr_weighted.
    const Eigen::Matrix4d turned = T * transform(exp_so3(Eigen::Vector3d(0, 0, 1e-3)), {0, 0, 0});
    const Objective pose_turned(robot, turned);
    const Objective weighted_turned(robot, Goal::weighted(turned, Vector6d::Ones()));
    EXPECT_NEAR(pose_turned.value(q, ws), 2.0 * weighted_turned.value(q, ws), 1e-12);
  }
}

TEST(LogGoal, ErrorMeasuresTestEveryComponentAgainstItsBound) {
  const Eigen::Matrix4d goal = transform(exp_so3(Eigen::Vector3d(0.3, -0.2, 0.1)), {10, 20, 30});
  // 2 mm along the goal's x, 0.5 mm along y, a turn of 0.4 rad about its z.
  const Eigen::Matrix4d pose =
      goal * transform(exp_so3(Eigen::Vector3d(0, 0, 0.4)), Eigen::Vector3d(2, 0.5, 0));
  const Goal inside = Goal::bounded(goal, six(2.5, 1, 1, 0, 0, kFree));
  EXPECT_NEAR(inside.error(pose).position, 0.0, 1e-12);
  EXPECT_NEAR(inside.error(pose).rotation, 0.0, 1e-12);
  const Goal box = Goal::bounded(goal, six(1, 1, 1, 0, 0, 0.1));
  EXPECT_NEAR(box.error(pose).position, 1.0, 1e-12);                  // x: 2 − 1
  EXPECT_NEAR(rotation_angle(box.error(pose).rotation), 0.3, 1e-12);  // rz: 0.4 − 0.1
  EXPECT_NEAR(goal_angle(GoalKind::kBounded, box.error(pose).rotation), 0.3, 1e-12);
  // In the base frame the offset is R_e (2, 0.5, 0): another box.
  const Goal base = Goal::bounded(goal, six(1, 1, 1, 0, 0, kFree), ErrorFrame::kBase);
  const Eigen::Vector3d offset = goal.topLeftCorner<3, 3>() * Eigen::Vector3d(2, 0.5, 0);
  EXPECT_NEAR(base.error(pose).position, (offset.cwiseAbs().array() - 1.0).maxCoeff(), 1e-12);
  // Weights of 0 free a component; the others are met exactly.
  const Goal free_yaw = Goal::weighted(goal, six(1, 1, 1, 1, 1, 0));
  EXPECT_NEAR(free_yaw.error(pose).position, 2.0, 1e-12);
  EXPECT_NEAR(free_yaw.error(pose).rotation, 0.0, 1e-12);
  const Goal free_all_but_x = Goal::weighted(goal, six(3, 0, 0, 0, 0, 0));
  EXPECT_TRUE(free_all_but_x.constrains_position());
  EXPECT_FALSE(free_all_but_x.constrains_rotation());
  // verify() judges by the same measures.
  const Robot robot = builtin_robot("ur5");
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3);
  const Eigen::Matrix4d at_q = forward_kinematics(robot, q);
  const Eigen::Matrix4d away = at_q * transform(exp_so3(Eigen::Vector3d(0, 0, 1.0)), {0, 0, 0.5});
  EXPECT_TRUE(
      verify(robot, Goal::bounded(away, six(0, 0, 0.6, 0, 0, kFree)), q, {1e-9, 1e-9}).reached());
  EXPECT_FALSE(
      verify(robot, Goal::bounded(away, six(0, 0, 0.4, 0, 0, kFree)), q, {1e-9, 1e-9}).reached());
}

TEST(LogGoal, CostIsContinuousAcrossABound) {
  const Robot robot = builtin_robot("ur5");
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3);
  const Eigen::Matrix4d T = forward_kinematics(robot, q);
  Workspace ws(robot);
  // The tool 1 mm ± δ from the goal along its x, inside a bound of 1 mm: f rises as δ², with no
  // step at the bound (TRAC-IK zeroes a component inside its bound, a step of b² there).
  for (const double delta : {-1e-4, 0.0, 1e-6, 1e-4}) {
    const Eigen::Matrix4d goal = T * transform(Eigen::Matrix3d::Identity(), {-(1.0 + delta), 0, 0});
    const Objective objective(robot, Goal::bounded(goal, six(1, kFree, kFree, 0, 0, 0)));
    const double f = objective.value(q, ws);
    const double excess = std::max(0.0, delta);
    EXPECT_NEAR(f, objective.lambda() * excess * excess, 1e-18) << delta;
  }
}

TEST(LogGoal, FactoriesRejectBadBoundsAndWeightsNamingTheComponent) {
  const Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  expect_input_error([&] { Goal::bounded(pose, six(1, 1, -1, 0, 0, 0)); }, "bounds[2] (z)");
  expect_input_error([&] { Goal::bounded(pose, six(1, 1, 1, NAN, 0, 0)); }, "bounds[3] (rx)");
  expect_input_error([&] { Goal::bounded(pose, Vector6d::Constant(kFree)); }, "free");
  expect_input_error([&] { Goal::weighted(pose, six(1, 1, 1, 1, 1, -2)); }, "weights[5] (rz)");
  expect_input_error([&] { Goal::weighted(pose, six(1, kFree, 1, 1, 1, 1)); }, "weights[1] (y)");
  expect_input_error([&] { Goal::weighted(pose, Vector6d::Zero()); }, "all 0");
  Eigen::Matrix4d sheared = pose;
  sheared(0, 1) = 0.1;
  expect_input_error([&] { Goal::weighted(sheared, Vector6d::Ones()); }, "SO(3)");
  expect_input_error([&] { Goal::met_by(GoalKind::kBounded, pose); }, "Goal::bounded");
  EXPECT_EQ(parse_goal_kind("bounded"), GoalKind::kBounded);
  EXPECT_EQ(parse_goal_kind("weighted"), GoalKind::kWeighted);
  EXPECT_EQ(parse_error_frame("tool"), ErrorFrame::kTool);
  EXPECT_EQ(parse_error_frame("base"), ErrorFrame::kBase);
  EXPECT_FALSE(parse_error_frame("world").has_value());
}

TEST(LogGoal, RightJacobianInverseMatchesFiniteDifferencesOfTheLogMap) {
  std::mt19937_64 rng(13);
  for (const double angle : {0.0, 1e-7, 1e-5, 1e-4, 2e-4, 0.1, 1.0, 2.0, 2.9}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::Vector3d phi = angle * test::random_unit_vector(rng);
      const Eigen::Matrix3d R = exp_so3(phi);
      Eigen::Matrix3d fd;
      constexpr double h = 1e-6;
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(c);
        fd.col(c) = (log_so3(R * exp_so3(d)) - log_so3(R * exp_so3(Eigen::Vector3d(-d)))) / (2 * h);
      }
      EXPECT_LT((so3_right_jacobian_inverse(phi) - fd).norm(), 1e-8) << angle;
      EXPECT_LT(
          (so3_right_jacobian_inverse(phi).transpose() - so3_right_jacobian_inverse(-phi)).norm(),
          1e-15);
    }
  }
}

// Gradient and residual Jacobian against central differences, on every paper robot, at
// configurations away from the kinks of the bounds (|e_k| within 1e-4 of a bound b_k > 0) and from
// the log map's cut at θ = π (θ > 3).
TEST(LogGoal, DerivativesMatchFiniteDifferencesAwayFromTheKinks) {
  std::mt19937_64 rng(17);
  for (const GoalKind kind : {GoalKind::kBounded, GoalKind::kWeighted}) {
    for (const std::string& name : builtin_robot_names()) {
      const Robot robot = builtin_robot(name);
      const int n = robot.dof();
      Workspace ws(robot), probe(robot);
      Eigen::VectorXd g(n), g_fd(n);
      ResidualJacobian J(12, n), J_fd(12, n);
      Eigen::Matrix<double, 6, Eigen::Dynamic> J6(6, n);
      int checked = 0;
      for (int sample = 0; sample < 200; ++sample) {
        const Objective objective(robot, test::random_goal(kind, robot, rng, sample));
        const Goal& goal = objective.goal();
        const Eigen::VectorXd q = test::random_configuration(robot, rng);
        const Vector6d e =
            log_pose_error(forward_kinematics(robot, q, ws), goal.pose(), goal.error_frame());
        const Vector6d scale = six(1, 1, 1, 0, 0, 0) * robot.length_scale() + six(0, 0, 0, 1, 1, 1);
        const bool near_kink =
            ((goal.bounds().array() > 0.0) &&
             ((e.cwiseAbs() - goal.bounds()).cwiseAbs().array() < 1e-4 * scale.array()))
                .any();
        if (e.tail<3>().norm() > 3.0 || near_kink) continue;
        ++checked;
        const auto value = [&](const Eigen::VectorXd& x) { return objective.value(x, probe); };
        const auto residual = [&](const Eigen::VectorXd& x) -> Vector12d {
          forward_kinematics(robot, x, probe);
          Vector12d r;
          objective.residual(probe, r);
          return r;
        };
        objective.value_and_gradient(q, ws, g);
        objective.residual_jacobian(ws, J);
        for (int i = 0; i < n; ++i) {
          const double h = test::finite_difference_step(robot, i);
          g_fd[i] = test::central_difference(value, q, i, h);
          J_fd.col(i) = test::central_difference(residual, q, i, h);
        }
        EXPECT_LE((g - g_fd).norm() / std::max(1.0, g.norm()), 1e-6) << name << " " << sample;
        EXPECT_LE((J - J_fd).norm() / std::max(1.0, J.norm()), 1e-6) << name << " " << sample;
        // log_residual is the same rows, position first.
        Vector6d r6;
        Vector12d r;
        objective.log_residual(ws, r6, J6);
        objective.residual(ws, r);
        EXPECT_EQ(r6.head<3>(), r.tail<3>());
        EXPECT_EQ(r6.tail<3>(), r.head<3>());
        EXPECT_EQ(J6.topRows<3>(), J.bottomRows<3>());
        EXPECT_EQ(J6.bottomRows<3>(), J.topRows<3>());
        Eigen::MatrixXd H(n, n);
        EXPECT_THROW(objective.hessian(ws, H), std::logic_error);
      }
      EXPECT_GE(checked, 100) << name << " " << to_string(kind);
    }
  }
}

}  // namespace
}  // namespace screwik
