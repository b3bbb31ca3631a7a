// The joint-space module: wrapping, the representative solvers return, limits, unit-free
// distances with 2π equivalence for continuous joints; and the length-unit table.
#include "screwik/joint_configuration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "screwik/length_unit.hpp"

namespace screwik {
namespace {

constexpr double kPi = std::numbers::pi;

// theta1 continuous about z, d2 along x within ±200, theta3 about z within ±4, d4 along y
// without limits, the tool at (1000, 0, 0): L = 1000 + 200 + 1000.
Robot test_robot() {
  std::vector<Joint> joints = {
      Joint::revolute("theta1", Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()),
      Joint::prismatic("d2", Eigen::Vector3d::UnitX()).with_limits(-200, 200),
      Joint::revolute("theta3", Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero())
          .with_limits(-4.0, 4.0),
      Joint::prismatic("d4", Eigen::Vector3d::UnitY())};
  Eigen::Matrix4d home = Eigen::Matrix4d::Identity();
  home(0, 3) = 1000.0;
  return Robot("test", joints, home, "mm");
}

TEST(JointConfiguration, WrapAngleMapsOntoMinusPiExclusiveToPiInclusive) {
  EXPECT_EQ(wrap_angle(kPi), kPi);
  EXPECT_EQ(wrap_angle(-kPi), kPi);
  EXPECT_EQ(wrap_angle(3 * kPi), kPi);
  EXPECT_EQ(wrap_angle(-3 * kPi), kPi);
  EXPECT_EQ(wrap_angle(0.0), 0.0);
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> angle(-100.0, 100.0);
  for (int k = 0; k < 1000; ++k) {
    const double a = angle(rng);
    const double w = wrap_angle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    const double turns = (a - w) / (2 * kPi);
    EXPECT_NEAR(turns, std::round(turns), 1e-13) << a;
  }
}

TEST(JointConfiguration, NormalizeWrapsContinuousJointsAndClampsLimitedOnes) {
  const Robot robot = test_robot();
  Eigen::VectorXd q(4);
  q << -kPi, 250.0, 4.5, -1e4;
  normalize(robot, q);
  EXPECT_EQ(q[0], kPi);    // continuous: −π wraps to π
  EXPECT_EQ(q[1], 200.0);  // clamped to its upper limit
  EXPECT_EQ(q[2], 4.0);    // a limited revolute joint is clamped, not wrapped
  EXPECT_EQ(q[3], -1e4);   // a prismatic joint without limits is left alone
  EXPECT_TRUE(robot.within_limits(q));

  // A group of joints alone: joints 2 and 3.
  Eigen::VectorXd group(2);
  group << -300.0, 7.0;
  normalize(robot, group, 1);
  EXPECT_EQ(group[0], -200.0);
  EXPECT_EQ(group[1], 4.0);
}

TEST(JointConfiguration, LeavesLimitsOnlyOnALimitAndOutwards) {
  const Robot robot = test_robot();
  const Joint& d2 = robot.joint(1);
  EXPECT_TRUE(leaves_limits(d2, 200.0, 1.0));
  EXPECT_TRUE(leaves_limits(d2, -200.0, -1.0));
  EXPECT_FALSE(leaves_limits(d2, 200.0, -1.0));
  EXPECT_FALSE(leaves_limits(d2, 0.0, 1.0));
  EXPECT_FALSE(leaves_limits(robot.joint(0), 1e9, 1.0));  // no limits
}

TEST(JointConfiguration, DistanceDividesLengthsByLAndComparesContinuousJointsModuloTwoPi) {
  const Robot robot = test_robot();
  const double L = robot.length_scale();
  EXPECT_DOUBLE_EQ(L, 2200.0);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(4), b = Eigen::VectorXd::Zero(4);
  a[0] = kPi - 0.1;
  b[0] = -kPi + 0.1;  // 0.2 apart across ±π
  EXPECT_NEAR(configuration_distance(robot, a, b), 0.2, 1e-12);
  a[0] = b[0] = 0.0;
  a[2] = 3.9;
  b[2] = -3.9;  // a limited joint: no wrap-around
  EXPECT_NEAR(configuration_distance(robot, a, b), 7.8, 1e-12);
  a[2] = b[2] = 0.0;
  a[1] = 110.0;
  a[3] = -110.0;
  EXPECT_NEAR(configuration_distance(robot, a, b), std::hypot(110.0, 110.0) / L, 1e-15);
  EXPECT_NEAR(scaled_norm(robot, a), std::hypot(110.0, 110.0) / L, 1e-15);
  // The same distance in metres: the measure does not depend on the unit.
  const Robot metres = robot.scaled(1e-3, "m");
  EXPECT_NEAR(configuration_distance(metres, 1e-3 * a, 1e-3 * b),
              configuration_distance(robot, a, b), 1e-15);
}

TEST(LengthUnit, KnowsTheCommonUnitsAndNothingElse) {
  EXPECT_EQ(metres_per_unit("m"), 1.0);
  EXPECT_EQ(metres_per_unit("mm"), 1e-3);
  EXPECT_EQ(metres_per_unit("\u00b5m"), 1e-6);
  EXPECT_EQ(metres_per_unit("um"), 1e-6);
  EXPECT_EQ(metres_per_unit("in"), 0.0254);
  EXPECT_EQ(metres_per_unit("ft"), 0.3048);
  EXPECT_FALSE(metres_per_unit("furlong"));
  EXPECT_FALSE(metres_per_unit(""));
}

}  // namespace
}  // namespace screwik
