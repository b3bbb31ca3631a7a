// solve_trajectory: warm starts, near restarts after a warm start off the branch, finite
// differences on non-uniform times, and branch-jump and branch-change flags, with a backend that
// knows the answers (support/oracle_backend.hpp).
#include "screwik/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/oracle_backend.hpp"

namespace screwik {
namespace {

struct Path {
  std::vector<Eigen::VectorXd> q;
  std::vector<TimedPose> poses;
};

Path path_through(const Robot& robot, const std::vector<Eigen::VectorXd>& q,
                  const std::vector<double>& t) {
  Path path{q, {}};
  for (std::size_t i = 0; i < q.size(); ++i) {
    path.poses.push_back({t[i], forward_kinematics(robot, q[i])});
  }
  return path;
}

SolverOptions no_restarts() {
  SolverOptions options;
  options.max_restarts = 0;
  return options;
}

TEST(Trajectory, WarmStartsDifferencesAndOneBranchJump) {
  const Robot robot = builtin_robot("3r");
  const std::vector<double> t = {0.0, 0.1, 0.3, 0.4, 0.6};
  std::vector<Eigen::VectorXd> q;
  for (int k = 0; k < 5; ++k) {
    Eigen::VectorXd qk(3);
    qk << 0.1 * k, 0.2 - 0.05 * k, 0.3;
    if (k >= 3) qk[0] += 1.0;  // a branch change between points 3 and 4
    q.push_back(qk);
  }
  const Path path = path_through(robot, q, t);
  auto oracle = std::make_shared<test::OracleBackend>("oracle", q);
  const Solver solver({oracle});
  const Eigen::VectorXd seed = Eigen::VectorXd::Constant(3, 0.05);

  const TrackingOptions tracking{.near_restarts = 2, .near_radius_rad = 0.2};
  const Trajectory trajectory =
      solve_trajectory(robot, path.poses, solver, no_restarts(), seed, tracking);

  ASSERT_EQ(trajectory.points.size(), 5u);
  EXPECT_EQ(trajectory.converged, 5);
  EXPECT_EQ(trajectory.jumps, 1);
  EXPECT_EQ(trajectory.branch_changes, std::vector<int>{3});
  // Point 3's warm start lands off the branch: two near restarts follow, the k-th drawn within
  // k/2 of the radius of point 2's solution; they land there too, which is then a branch change.
  ASSERT_EQ(oracle->seeds.size(), 7u);
  EXPECT_EQ(oracle->seeds[0], seed);
  for (std::size_t i = 1; i <= 3; ++i) EXPECT_EQ(oracle->seeds[i], q[i - 1]);  // warm starts
  for (int k = 1; k <= 2; ++k) {
    const Eigen::VectorXd offset = oracle->seeds[3 + static_cast<std::size_t>(k)] - q[2];
    EXPECT_GT(offset.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LE(offset.cwiseAbs().maxCoeff(), 0.1 * k + 1e-15) << k;
  }
  EXPECT_EQ(oracle->seeds[6], q[3]);
  for (std::size_t i = 0; i < 5; ++i) {
    const TrajectoryPoint& point = trajectory.points[i];
    EXPECT_LT((point.q - q[i]).norm(), 1e-12);
    EXPECT_EQ(point.jump, i == 3) << i;
    EXPECT_EQ(point.branch_change, i == 3) << i;
    EXPECT_EQ(point.phase, TrackingPhase::kWarmStart) << i;
    EXPECT_EQ(point.status, SolveStatus::kConverged);
    EXPECT_EQ(point.iterations, i == 3 ? 3 : 1) << i;  // every run of the point adds up
    EXPECT_EQ(point.target.t, t[i]);
    EXPECT_LT(point.err_rot, 1e-12);
    EXPECT_LT(point.err_pos, 1e-9);
    EXPECT_LT((point.achieved_position - path.poses[i].pose.topRightCorner<3, 1>()).norm(), 1e-9);
  }

  // Velocities: central differences, one-sided at the ends.
  auto near = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return (a - b).norm() < 1e-9;
  };
  EXPECT_TRUE(near(trajectory.points[0].velocity, (q[1] - q[0]) / 0.1));
  EXPECT_TRUE(near(trajectory.points[2].velocity, (q[3] - q[1]) / 0.3));
  EXPECT_TRUE(near(trajectory.points[4].velocity, (q[4] - q[3]) / 0.2));
  // Accelerations: second differences on the uneven steps, the ends copying their neighbour.
  const Eigen::VectorXd a1 = 2.0 * ((q[2] - q[1]) / 0.2 - (q[1] - q[0]) / 0.1) / 0.3;
  const Eigen::VectorXd a3 = 2.0 * ((q[4] - q[3]) / 0.2 - (q[3] - q[2]) / 0.1) / 0.3;
  EXPECT_TRUE(near(trajectory.points[1].acceleration, a1));
  EXPECT_TRUE(near(trajectory.points[3].acceleration, a3));
  EXPECT_TRUE(near(trajectory.points[0].acceleration, a1));
  EXPECT_TRUE(near(trajectory.points[4].acceleration, a3));
}

TEST(Trajectory, TwoPosesHaveTheirVelocityAndZeroAcceleration) {
  const Robot robot = builtin_robot("3r");
  Eigen::VectorXd q0(3), q1(3);
  q0 << 0.1, 0.2, 0.3;
  q1 << 0.2, 0.1, 0.35;
  const Path path = path_through(robot, {q0, q1}, {0.0, 0.5});
  const Solver solver({std::make_shared<test::OracleBackend>("oracle", path.q)});
  const Trajectory trajectory =
      solve_trajectory(robot, path.poses, solver, no_restarts(), q0, TrackingOptions{});
  ASSERT_EQ(trajectory.points.size(), 2u);
  for (const TrajectoryPoint& point : trajectory.points) {
    EXPECT_LT((point.velocity - (q1 - q0) / 0.5).norm(), 1e-9);
    ASSERT_EQ(point.acceleration.size(), 3);
    EXPECT_EQ(point.acceleration, Eigen::VectorXd::Zero(3));
  }
}

TEST(Trajectory, PrismaticJumpThresholdScalesWithTheRobotSize) {
  const Robot robot = builtin_robot("3p");
  const double bound = 0.5 * robot.length_scale() / (2.0 * std::numbers::pi);
  std::vector<Eigen::VectorXd> q(3, Eigen::VectorXd::Zero(3));
  q[1][2] = 0.9 * bound;            // below the bound: no jump
  q[2][2] = q[1][2] + 1.1 * bound;  // above it: a jump
  const Path path = path_through(robot, q, {0.0, 1.0, 2.0});
  const Solver solver({std::make_shared<test::OracleBackend>("oracle", q)});
  const Trajectory trajectory = solve_trajectory(robot, path.poses, solver, no_restarts(), q[0],
                                                 TrackingOptions{.jump_rad = 0.5});
  EXPECT_FALSE(trajectory.points[1].jump);
  EXPECT_TRUE(trajectory.points[2].jump);
  EXPECT_EQ(trajectory.jumps, 1);
}

TEST(Trajectory, UnreachedPointsKeepTheirStatusAndAreNotCounted) {
  const Robot robot = builtin_robot("3r");
  const std::vector<Eigen::VectorXd> q(2, Eigen::VectorXd::Zero(3));
  Path path = path_through(robot, q, {0.0, 0.5});
  path.poses[1].pose(0, 3) += 50.0;  // 50 mm off every answer the oracle knows
  const Solver solver({std::make_shared<test::OracleBackend>("oracle", q)});
  const Trajectory trajectory =
      solve_trajectory(robot, path.poses, solver, no_restarts(), q[0], TrackingOptions{});
  EXPECT_EQ(trajectory.converged, 1);
  EXPECT_EQ(trajectory.points[1].status, SolveStatus::kLocalMinimum);
  EXPECT_NEAR(trajectory.points[1].err_pos, 50.0, 1e-9);
}

TEST(Trajectory, RejectsPathsTooShortOrOutOfOrder) {
  const Robot robot = builtin_robot("3r");
  const std::vector<Eigen::VectorXd> q(2, Eigen::VectorXd::Zero(3));
  const Solver solver({std::make_shared<test::OracleBackend>("oracle", q)});
  const Path one = path_through(robot, {q[0]}, {0.0});
  EXPECT_THROW(solve_trajectory(robot, one.poses, solver, no_restarts(), q[0], TrackingOptions{}),
               InputError);
  const Path backwards = path_through(robot, q, {1.0, 1.0});
  EXPECT_THROW(
      solve_trajectory(robot, backwards.poses, solver, no_restarts(), q[0], TrackingOptions{}),
      InputError);
}

}  // namespace
}  // namespace screwik
