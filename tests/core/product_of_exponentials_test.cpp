// Forward kinematics (paper eq. 1) against the paper's printed goal poses (eqs. 76, 78) and a
// generic matrix exponential; the space Jacobian against finite differences of FK.
#include "screwik/product_of_exponentials.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "core/finite_differences.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "support/paper_reference.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

std::vector<Robot> paper_and_random_robots(int random_count, std::uint64_t seed) {
  std::vector<Robot> robots;
  for (const std::string& name : builtin_robot_names()) robots.push_back(builtin_robot(name));
  std::mt19937_64 rng(seed);
  for (int k = 0; k < random_count; ++k) robots.push_back(test::random_chain(rng));
  return robots;
}

// The printed value's last digit, as an integer: compares 4-decimal roundings exactly.
long long fourth_decimal(double x) { return std::llround(x * 1e4); }

TEST(ProductOfExponentials, PaperGoalPosesMatchThePrintedOnesToFourDecimals) {
  int robots_checked = 0;
  for (const test::PaperRobot& paper : test::paper_robots()) {
    if (!paper.has_goal) continue;
    ++robots_checked;
    const Eigen::Matrix4d T =
        forward_kinematics(builtin_robot(paper.builtin_name), paper.theta_goal);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) {
        EXPECT_EQ(fourth_decimal(T(r, c)), fourth_decimal(paper.T_goal_printed(r, c)))
            << paper.paper_name << " T(" << r << ", " << c << ") = " << T(r, c);
        // Rounded to 4 decimals, a printed value is within half a unit of the last digit.
        EXPECT_LE(std::abs(T(r, c) - paper.T_goal_printed(r, c)), 5e-5 + 1e-12)
            << paper.paper_name << " T(" << r << ", " << c << ")";
      }
    }
  }
  EXPECT_EQ(robots_checked, 4);  // SCARA, UR5, Stanford Arm, WAM7R
}

TEST(ProductOfExponentials, PaperGoalPosesMatchTheFloat64Reference) {
  for (const test::PaperRobot& paper : test::paper_robots()) {
    if (!paper.has_goal) continue;
    const Eigen::Matrix4d T =
        forward_kinematics(builtin_robot(paper.builtin_name), paper.theta_goal);
    EXPECT_LE((T - paper.T_goal_computed).norm(), 1e-9 * paper.T_goal_computed.norm())
        << paper.paper_name;
  }
}

TEST(ProductOfExponentials, BuiltinModelsAreThePaperTables) {
  for (const test::PaperRobot& paper : test::paper_robots()) {
    const Robot robot = builtin_robot(paper.builtin_name);
    ASSERT_EQ(robot.dof(), static_cast<int>(paper.joint_types.size())) << paper.paper_name;
    for (int i = 0; i < robot.dof(); ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      EXPECT_EQ(to_string(robot.joint(i).type), paper.joint_types[k])
          << paper.paper_name << " " << i;
      EXPECT_EQ(robot.joint(i).omega, paper.omega[k]) << paper.paper_name << " joint " << i + 1;
      EXPECT_EQ(robot.joint(i).v, paper.v[k]) << paper.paper_name << " joint " << i + 1;
    }
    EXPECT_EQ(robot.home(), paper.M) << paper.paper_name;
    EXPECT_EQ(robot.length_unit(), "mm");
  }
}

TEST(ProductOfExponentials, HomeConfigurationGivesTheHomePose) {
  for (const Robot& robot : paper_and_random_robots(20, 31)) {
    EXPECT_EQ(forward_kinematics(robot, Eigen::VectorXd::Zero(robot.dof())), robot.home());
  }
}

// Eq. 1 evaluated independently: the product of generic matrix exponentials of [S_i]θ_i.
TEST(ProductOfExponentials, ForwardKinematicsIsTheProductOfMatrixExponentials) {
  std::mt19937_64 rng(32);
  for (const Robot& robot : paper_and_random_robots(100, 33)) {
    Workspace ws(robot);
    for (int sample = 0; sample < 5; ++sample) {
      const Eigen::VectorXd q = test::random_configuration(robot, rng);
      Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
      for (int i = 0; i < robot.dof(); ++i) {
        const Vector6d s = robot.joint(i).screw() * q[i];
        Eigen::Matrix4d twist = Eigen::Matrix4d::Zero();
        twist.topLeftCorner<3, 3>() = hat(s.head<3>());
        twist.topRightCorner<3, 1>() = s.tail<3>();
        expected = expected * twist.exp();
      }
      expected = expected * robot.home();
      const Eigen::Matrix4d& T = forward_kinematics(robot, q, ws);
      EXPECT_LE((T - expected).norm(), 1e-12 * robot.length_scale()) << robot.name();
      EXPECT_EQ(forward_kinematics(robot, q), T);  // the allocating convenience form
    }
  }
}

// Column i of J_s is the space twist S'_i with [S'_i] = (∂T/∂θ_i) T⁻¹ (Modern Robotics §5.1.1).
TEST(ProductOfExponentials, SpaceJacobianMatchesFiniteDifferencesOfForwardKinematics) {
  std::mt19937_64 rng(36);
  double worst = 0.0;
  for (const Robot& robot : paper_and_random_robots(200, 37)) {
    const int samples = robot.name().rfind("random", 0) == 0 ? 5 : 200;
    Workspace ws(robot);
    Workspace probe(robot);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, robot.dof());
    const auto pose = [&](const Eigen::VectorXd& x) -> Eigen::Matrix4d {
      return forward_kinematics(robot, x, probe);
    };
    for (int sample = 0; sample < samples; ++sample) {
      const Eigen::VectorXd q = test::random_configuration(robot, rng);
      const Eigen::Matrix4d T_inv = inverse_se3(forward_kinematics(robot, q, ws));
      space_jacobian(ws, J);
      for (int i = 0; i < robot.dof(); ++i) {
        const double h = test::finite_difference_step(robot, i);
        const Eigen::Matrix4d twist = test::central_difference(pose, q, i, h) * T_inv;
        Vector6d fd;
        fd << vee(twist.topLeftCorner<3, 3>()), twist.topRightCorner<3, 1>();
        // The linear part inherits the rounding of the tool position (ε·|p|/h), so it is
        // measured against L rather than against |v'_i|, which may be tiny.
        const Vector6d difference = J.col(i) - fd;
        const double error = std::max(difference.head<3>().norm(),
                                      difference.tail<3>().norm() / robot.length_scale());
        worst = std::max(worst, error);
        EXPECT_LE(error, 1e-8) << robot.name() << " joint " << i + 1;
      }
    }
  }
  RecordProperty("max_jacobian_error_relative_to_L", (::testing::Message() << worst).GetString());
}

TEST(ProductOfExponentials, ScaledRobotHasScaledForwardKinematics) {
  std::mt19937_64 rng(38);
  const double k = 1e-3;
  for (const Robot& robot : paper_and_random_robots(20, 39)) {
    const Robot scaled = robot.scaled(k, "m");
    for (int sample = 0; sample < 10; ++sample) {
      Eigen::VectorXd q = test::random_configuration(robot, rng);
      Eigen::VectorXd q_scaled = q;
      for (int i = 0; i < robot.dof(); ++i) {
        if (robot.joint(i).is_prismatic()) q_scaled[i] *= k;
      }
      Eigen::Matrix4d expected = forward_kinematics(robot, q);
      expected.topRightCorner<3, 1>() *= k;
      EXPECT_LE((forward_kinematics(scaled, q_scaled) - expected).norm(),
                1e-12 * (1.0 + k * robot.length_scale()));
    }
  }
}

TEST(ProductOfExponentials, ConvenienceFormRejectsAWrongNumberOfJointValues) {
  const Robot ur5 = builtin_robot("ur5");
  EXPECT_THROW(forward_kinematics(ur5, Eigen::VectorXd::Zero(5)), InputError);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[3] = std::nan("");
  EXPECT_THROW(forward_kinematics(ur5, q), InputError);
}

}  // namespace
}  // namespace screwik
