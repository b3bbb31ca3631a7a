// The goals beside the full pose (goal.hpp): each objective's value against its definition from
// screwik's FK, each goal's error measures, the checks of the factories, and the pose goal being
// the paper's objective unchanged. (Derivatives: objective_test.cpp.)
#include "screwik/goal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "screwik/error.hpp"
#include "screwik/lie_group.hpp"
#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/verification.hpp"
#include "support/input_error_checks.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

static_assert(!std::is_constructible_v<Objective, Robot, const Goal&>);
static_assert(!std::is_constructible_v<Objective, Robot&&, const Goal&, double>);
static_assert(std::is_constructible_v<Objective, const Robot&, const Goal&>);

// f of each goal from its definition (objective.hpp), by FK.
double definition(const Goal& goal, double lambda, const Eigen::Matrix4d& T) {
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const Eigen::Vector3d P = T.topRightCorner<3, 1>();
  switch (goal.kind()) {
    case GoalKind::kPose:
      return (R - goal.rotation()).squaredNorm() + lambda * (P - goal.position()).squaredNorm();
    case GoalKind::kPosition:
      return (P - goal.position()).squaredNorm();
    case GoalKind::kOrientation:
      return (R - goal.rotation()).squaredNorm();
    case GoalKind::kAxis:
      return (R * goal.tool_axis() - goal.base_direction()).squaredNorm() +
             lambda * (P - goal.position()).squaredNorm();
    case GoalKind::kBounded:
    case GoalKind::kWeighted:
      break;  // log_goal_test.cpp
  }
  return NAN;
}

TEST(Goal, EachObjectiveIsItsDefinitionAndItsResidualSquared) {
  std::mt19937_64 rng(7);
  for (const std::string& name : builtin_robot_names()) {
    const Robot robot = builtin_robot(name);
    Workspace ws(robot);
    for (const GoalKind kind :
         {GoalKind::kPose, GoalKind::kPosition, GoalKind::kOrientation, GoalKind::kAxis}) {
      for (int sample = 0; sample < 50; ++sample) {
        const Goal goal = test::random_goal(kind, robot, rng, sample);
        const Objective objective(robot, goal);
        const Eigen::Matrix4d& T =
            forward_kinematics(robot, test::random_configuration(robot, rng), ws);
        const double f = definition(goal, robot.default_lambda(), T);
        EXPECT_NEAR(objective.value(ws), f, 1e-12 * std::max(1.0, f))
            << name << " " << to_string(kind);
        Vector12d r;
        objective.residual(ws, r);
        EXPECT_NEAR(r.squaredNorm(), f, 1e-12 * std::max(1.0, f)) << name << " " << to_string(kind);
        // The rows a goal does not constrain are zero.
        if (kind == GoalKind::kPosition) EXPECT_EQ(r.head<9>().norm(), 0.0);
        if (kind == GoalKind::kOrientation) EXPECT_EQ(r.tail<3>().norm(), 0.0);
        if (kind == GoalKind::kAxis) EXPECT_EQ(r.segment<6>(3).norm(), 0.0);
      }
    }
  }
}

TEST(Goal, PoseGoalIsThePaperObjectiveUnchanged) {
  std::mt19937_64 rng(8);
  const Robot robot = builtin_robot("ur5");
  Workspace ws(robot);
  Eigen::VectorXd g1(6), g2(6);
  for (int sample = 0; sample < 20; ++sample) {
    const Eigen::Matrix4d target = test::random_target(robot, rng, sample);
    const Objective by_matrix(robot, target);
    const Objective by_goal(robot, Goal::pose(target));
    const Eigen::VectorXd q = test::random_configuration(robot, rng);
    EXPECT_EQ(by_matrix.value_and_gradient(q, ws, g1), by_goal.value_and_gradient(q, ws, g2));
    EXPECT_EQ(g1, g2);
    EXPECT_EQ(by_goal.lambda(), robot.default_lambda());
    EXPECT_EQ(by_goal.position_weight(), robot.default_lambda());
  }
}

TEST(Goal, ErrorMeasuresAreEachGoalsOwn) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = Eigen::Vector3d(1, 2, 3);
  const Eigen::Vector3d P_e(1, 2, 5);
  const PoseError position = Goal::position(P_e).error(T);
  EXPECT_EQ(position.rotation, 0.0);
  EXPECT_DOUBLE_EQ(position.position, 2.0);
  const PoseError orientation = Goal::orientation(Eigen::Matrix3d::Identity()).error(T);
  EXPECT_DOUBLE_EQ(orientation.rotation, (R - Eigen::Matrix3d::Identity()).norm());
  EXPECT_EQ(orientation.position, 0.0);
  // The tool z axis tilted by 0.3 rad about x, asked along the base z: ‖Ra − d‖ = 2 sin(0.15).
  // Spinning about the axis changes nothing.
  const Goal axis = Goal::axis(P_e, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ());
  const PoseError tilted = axis.error(T);
  EXPECT_NEAR(tilted.rotation, 2.0 * std::sin(0.15), 1e-15);
  EXPECT_DOUBLE_EQ(tilted.position, 2.0);
  Eigen::Matrix4d spun = T;
  spun.topLeftCorner<3, 3>() =
      R * Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(axis.error(spun).rotation, tilted.rotation, 1e-15);
  // As angles: the tilt of the axis (0.3 rad) and the rotation between R and I (0.3 rad too).
  EXPECT_NEAR(goal_angle(GoalKind::kAxis, tilted.rotation), 0.3, 1e-14);
  EXPECT_NEAR(goal_angle(GoalKind::kOrientation, orientation.rotation), 0.3, 1e-14);
  EXPECT_NEAR(goal_angle(GoalKind::kPose, orientation.rotation), 0.3, 1e-14);
  EXPECT_EQ(goal_angle(GoalKind::kPosition, position.rotation), 0.0);
}

TEST(Goal, VerifyJudgesByTheGoalsOwnTest) {
  const Robot robot = builtin_robot("ur5");
  const Eigen::VectorXd q = robot.nominal_configuration();
  const Eigen::Matrix4d T = forward_kinematics(robot, q);
  Eigen::Matrix4d turned = T;
  turned.topLeftCorner<3, 3>() =
      T.topLeftCorner<3, 3>() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const PoseTolerance tight{1e-9, 1e-9};
  EXPECT_FALSE(verify(robot, Goal::pose(turned), q, tight).reached());
  EXPECT_TRUE(verify(robot, Goal::met_by(GoalKind::kPosition, turned), q, tight).reached());
  // Turned about the tool z axis: the axis goal on z is met, one on x is not.
  EXPECT_TRUE(verify(robot, Goal::met_by(GoalKind::kAxis, turned), q, tight).reached());
  EXPECT_FALSE(
      verify(robot, Goal::met_by(GoalKind::kAxis, turned, Eigen::Vector3d::UnitX()), q, tight)
          .reached());
  Eigen::Matrix4d moved = T;
  moved(0, 3) += 10.0;
  EXPECT_TRUE(verify(robot, Goal::met_by(GoalKind::kOrientation, moved), q, tight).reached());
  EXPECT_FALSE(verify(robot, Goal::met_by(GoalKind::kAxis, moved), q, tight).reached());
}

using test::expect_input_error;

TEST(Goal, FactoriesRejectBadFieldsNamingThem) {
  const Eigen::Vector3d p(1, 2, 3), z = Eigen::Vector3d::UnitZ();
  expect_input_error([&] { Goal::axis(p, Eigen::Vector3d(0, 0, 2), z); }, "axis");
  expect_input_error([&] { Goal::axis(p, z, Eigen::Vector3d(0, 0.5, 0.5)); }, "direction");
  expect_input_error([&] { Goal::axis(p, Eigen::Vector3d::Zero(), z); }, "unit vector");
  expect_input_error([&] { Goal::position(Eigen::Vector3d(NAN, 0, 0)); }, "position");
  expect_input_error([&] { Goal::orientation(2.0 * Eigen::Matrix3d::Identity()); }, "SO(3)");
  expect_input_error([&] { Goal::orientation(-Eigen::Matrix3d::Identity()); }, "SO(3)");
  Eigen::Matrix4d sheared = Eigen::Matrix4d::Identity();
  sheared(0, 1) = 0.1;
  expect_input_error([&] { Goal::pose(sheared); }, "SO(3)");
  const Robot robot = builtin_robot("3r");
  expect_input_error([&] { Objective(robot, Goal::position(p), -1.0); }, "lambda");
}

TEST(Goal, KindsHaveTheirNames) {
  for (const GoalKind kind : {GoalKind::kPose, GoalKind::kPosition, GoalKind::kOrientation,
                              GoalKind::kAxis, GoalKind::kBounded, GoalKind::kWeighted}) {
    EXPECT_EQ(parse_goal_kind(to_string(kind)), kind);
  }
  EXPECT_EQ(std::string(to_string(GoalKind::kOrientation)), "orientation");
  EXPECT_FALSE(parse_goal_kind("Pose").has_value());
  EXPECT_FALSE(parse_goal_kind("").has_value());
  const std::vector<std::string> kinds = {"pose", "position", "orientation",
                                          "axis", "bounded",  "weighted"};
  EXPECT_EQ(goal_kind_names(), kinds);
  for (const std::string& name : goal_kind_names())
    EXPECT_EQ(to_string(*parse_goal_kind(name)), name);
  const std::vector<std::string> frames = {"tool", "base"};
  EXPECT_EQ(error_frame_names(), frames);
  for (const std::string& name : frames) EXPECT_EQ(to_string(*parse_error_frame(name)), name);
  EXPECT_FALSE(parse_error_frame("world").has_value());
}

}  // namespace
}  // namespace screwik
