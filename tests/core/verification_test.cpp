// verify(): FK of a configuration against a target, the tolerances and the limits, checked
// against the planar 3R arm's kinematics written out by hand.
#include "screwik/verification.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "screwik/model_file.hpp"

namespace screwik {
namespace {

// The 3R arm of Table 1: three 400 mm links in the plane z = 1 mm, joints about z.
Eigen::Matrix4d planar_3r_pose(const Eigen::Vector3d& q) {
  const double a = q[0], b = q[0] + q[1], c = q[0] + q[1] + q[2];
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<2, 2>() << std::cos(c), -std::sin(c), std::sin(c), std::cos(c);
  pose(0, 3) = 400.0 * (std::cos(a) + std::cos(b) + std::cos(c));
  pose(1, 3) = 400.0 * (std::sin(a) + std::sin(b) + std::sin(c));
  pose(2, 3) = 1.0;
  return pose;
}

Eigen::Matrix4d rotated_about_z(const Eigen::Matrix4d& pose, double angle) {
  Eigen::Matrix4d out = pose;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  rotation.topLeftCorner<2, 2>() << std::cos(angle), -std::sin(angle), std::sin(angle),
      std::cos(angle);
  out.topLeftCorner<3, 3>() = pose.topLeftCorner<3, 3>() * rotation;
  return out;
}

TEST(Verification, ExactConfigurationReachesItsPose) {
  const Robot robot = builtin_robot("3r");
  const Eigen::Vector3d q(0.3, -1.1, 2.0);
  const Verification v = verify(robot, planar_3r_pose(q), q, {1e-12, 1e-9});
  EXPECT_TRUE(v.reached());
  EXPECT_TRUE(v.within_limits);
  EXPECT_TRUE(v.within_tolerance);
  EXPECT_LT(v.error.rotation, 1e-12);
  EXPECT_LT(v.error.position, 1e-9);
}

TEST(Verification, PositionErrorIsTheDistanceToTheTarget) {
  const Robot robot = builtin_robot("3r");
  const Eigen::Vector3d q(0.3, -1.1, 2.0);
  Eigen::Matrix4d target = planar_3r_pose(q);
  target(0, 3) += 0.3;
  target(2, 3) -= 0.4;  // 0.5 mm away
  const Verification v = verify(robot, target, q, {1e-9, 0.6});
  EXPECT_NEAR(v.error.position, 0.5, 1e-9);
  EXPECT_TRUE(v.reached());
  EXPECT_FALSE(verify(robot, target, q, {1e-9, 0.4}).reached());
}

TEST(Verification, RotationErrorIsTheFrobeniusNormOfTheDifference) {
  const Robot robot = builtin_robot("3r");
  const Eigen::Vector3d q(-0.7, 0.2, 0.9);
  const double angle = 1e-3;
  const Eigen::Matrix4d target = rotated_about_z(planar_3r_pose(q), angle);
  // ‖Rz(a) − I‖_F = 2√2 sin(a/2).
  const double expected = 2.0 * std::sqrt(2.0) * std::sin(angle / 2.0);
  const Verification v = verify(robot, target, q, {1.01 * expected, 1e-9});
  EXPECT_NEAR(v.error.rotation, expected, 1e-12);
  EXPECT_TRUE(v.within_tolerance);
  EXPECT_FALSE(verify(robot, target, q, {0.99 * expected, 1e-9}).within_tolerance);
}

TEST(Verification, ToleranceBoundsAreInclusive) {
  const Robot robot = builtin_robot("3r");
  const Eigen::Vector3d q(0.0, 0.0, 0.0);
  EXPECT_TRUE(verify(robot, planar_3r_pose(q), q, {0.0, 0.0}).within_tolerance);
}

TEST(Verification, OutsideTheLimitsIsNotReachedButTheErrorsAreMeasured) {
  const Robot robot = builtin_robot("3p");  // prismatic joints within ±200 mm
  const Eigen::Vector3d q(250.0, 0.0, 0.0);
  // d1 moves along z: the tool is at (400, 400, 400 + d1).
  Eigen::Matrix4d target = Eigen::Matrix4d::Identity();
  target.topRightCorner<3, 1>() << 400.0, 400.0, 650.0;
  const Verification v = verify(robot, target, q, {1e-9, 1e-9});
  EXPECT_FALSE(v.within_limits);
  EXPECT_TRUE(v.within_tolerance);
  EXPECT_FALSE(v.reached());
  EXPECT_LT(v.error.position, 1e-9);
}

TEST(Verification, WrongSizeOrNonFiniteConfigurationIsNeverReached) {
  const Robot robot = builtin_robot("3r");
  const Eigen::Matrix4d target = planar_3r_pose(Eigen::Vector3d::Zero());
  const Verification short_q = verify(robot, target, Eigen::VectorXd::Zero(2), {1.0, 1.0});
  EXPECT_FALSE(short_q.within_limits);
  EXPECT_FALSE(short_q.within_tolerance);
  EXPECT_TRUE(std::isnan(short_q.error.rotation));
  EXPECT_TRUE(std::isnan(short_q.error.position));

  Eigen::VectorXd nan_q = Eigen::VectorXd::Zero(3);
  nan_q[1] = std::numeric_limits<double>::quiet_NaN();
  const Verification nan = verify(robot, target, nan_q, {1e9, 1e9});
  EXPECT_FALSE(nan.within_limits);
  EXPECT_FALSE(nan.within_tolerance);
}

TEST(Verification, WorkspaceFormLeavesFkInTheWorkspace) {
  const Robot robot = builtin_robot("3r");
  const Eigen::Vector3d q(0.4, 0.5, -0.6);
  Workspace ws(robot);
  const Verification v = verify(robot, planar_3r_pose(q), q, {1e-12, 1e-9}, ws);
  EXPECT_TRUE(v.reached());
  EXPECT_LT((ws.pose - planar_3r_pose(q)).norm(), 1e-9);
}

// Err_R as an angle: rotation_angle(‖R − R_e‖_F) against Eigen's angle-axis of R_eᵀR, for angles
// across (0, π), and rotation_error_of_angle as its inverse.
TEST(Verification, RotationAngleOfErrRIsTheAngleBetweenTheRotations) {
  for (int k = 1; k < 200; ++k) {
    const double angle = k * 3.14159265358979 / 200.0;
    const Eigen::Vector3d axis = Eigen::Vector3d(std::sin(k), std::cos(3.0 * k), 0.5).normalized();
    const Eigen::Matrix3d target = Eigen::AngleAxisd(0.1 * k, Eigen::Vector3d::UnitZ()).matrix();
    const Eigen::Matrix3d reached = target * Eigen::AngleAxisd(angle, axis).matrix();
    const double err_rot = (reached - target).norm();
    const double expected =
        Eigen::AngleAxisd(Eigen::Matrix3d(target.transpose() * reached)).angle();
    EXPECT_NEAR(rotation_angle(err_rot), expected, 1e-12) << "angle " << angle;
    EXPECT_NEAR(rotation_error_of_angle(expected), err_rot, 1e-12) << "angle " << angle;
  }
  EXPECT_EQ(rotation_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(rotation_error_of_angle(4.0), 2.0 * std::sqrt(2.0));
}

}  // namespace
}  // namespace screwik
