// Path tracking through singularities (solve_trajectory with lm and niccd) against Hawkins' closed
// form for the UR5 (support/ur_analytic_ik.hpp): straight lines from Θ = 0.3 rad in every joint,
// where a warm start alone stalls at the stretched-arm singularity, and a path that crosses ±π in
// a continuous joint. Every solve is bounded by restart counts, never by the clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stop_token>
#include <string>
#include <vector>

#include "screwik/joint_configuration.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/registry.hpp"
#include "screwik/trajectory.hpp"
#include "support/ur_analytic_ik.hpp"

namespace screwik {
namespace {

constexpr double kNoBudget = std::numeric_limits<double>::infinity();

// A straight line of `points` poses from FK(start), `length` along `direction`, the orientation
// kept, 10 ms apart.
std::vector<TimedPose> line_from(const Robot& robot, const Eigen::VectorXd& start,
                                 const Eigen::Vector3d& direction, double length, int points) {
  const Eigen::Matrix4d first = forward_kinematics(robot, start);
  std::vector<TimedPose> path;
  for (int k = 0; k < points; ++k) {
    Eigen::Matrix4d pose = first;
    pose.topRightCorner<3, 1>() += direction * (length * k / (points - 1));
    path.push_back({0.01 * k, pose});
  }
  return path;
}

double largest_step(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

SolverOptions restart_bound() {
  SolverOptions options;
  options.time_budget_ms = kNoBudget;
  options.max_restarts = 100;
  return options;
}

struct Line {
  const char* name;
  Eigen::Vector3d direction;
  int reachable;  // the points the closed form reaches, as the issue counted them
  int points;     // the first points of the 101, 2 mm apart: the reachable ones and 5 more
};

class UrLineTracking : public ::testing::TestWithParam<std::string> {};

// The lines: 0.2 m in −z and in −y from Θ = 0.3 (101 points), where a warm-started lm
// without restarts converged on 11 of 55 and 27 of 61 of the points the closed form reaches. The
// start branch ends there (its shoulder can no longer reach the line): the tracker must go on,
// on another branch, and report that change at the point where the start branch ended. The lines
// stop 5 points past the reachable ones: each point beyond spends every restart in vain.
TEST_P(UrLineTracking, ConvergesWhereTheClosedFormDoesAndStaysOnTheStartBranch) {
  if (!BackendRegistry::global().contains(GetParam())) GTEST_SKIP() << GetParam();
  const test::UrGeometry geometry = test::ur5_geometry();
  const Robot robot = test::ur_robot(geometry);
  const Solver solver = make_solver(GetParam());
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(6, 0.3);
  for (const Line& line : {Line{"-z", -Eigen::Vector3d::UnitZ(), 55, 60},
                           Line{"-y", -Eigen::Vector3d::UnitY(), 61, 66}}) {
    SCOPED_TRACE(line.name);
    const std::vector<TimedPose> path =
        line_from(robot, start, line.direction, 0.002 * (line.points - 1), line.points);
    const Trajectory trajectory =
        solve_trajectory(robot, path, solver, restart_bound(), start, TrackingOptions{});

    // The analytic start branch: from Θ = 0.3, at each point the closed-form solution nearest the
    // branch's previous one, while one lies within 0.3 rad of it in every joint.
    Eigen::VectorXd branch = start;
    bool branch_continues = true;
    int reachable = 0, on_branch = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const std::vector<Eigen::VectorXd> analytic = test::ur_inverse(geometry, path[i].pose);
      reachable += !analytic.empty();
      const TrajectoryPoint& point = trajectory.points[i];
      if (!analytic.empty()) EXPECT_TRUE(point.status == SolveStatus::kConverged) << "point " << i;
      if (point.status == SolveStatus::kConverged) {
        EXPECT_LT(point.err_pos, 1e-6) << i;  // by FK, independent of the solver's claim
      }
      if (!branch_continues) continue;
      double nearest = std::numeric_limits<double>::infinity();
      Eigen::VectorXd next = branch;
      for (Eigen::VectorXd candidate : analytic) {
        nearest_turn(robot, candidate, branch);
        const double step = largest_step(candidate, branch);
        if (step < nearest) {
          nearest = step;
          next = candidate;
        }
      }
      if (nearest > 0.3) {
        branch_continues = false;
        continue;
      }
      branch = next;
      ++on_branch;
      if (i > 0) {
        EXPECT_LE(largest_step(point.q, trajectory.points[i - 1].q), 0.3) << "point " << i;
        EXPECT_FALSE(point.branch_change) << "point " << i;
      }
    }
    EXPECT_EQ(reachable, line.reachable);
    EXPECT_GE(on_branch, 10);
    EXPECT_GE(trajectory.converged, reachable);
    ASSERT_FALSE(trajectory.branch_changes.empty());
    EXPECT_EQ(trajectory.branch_changes.front(), on_branch);
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, UrLineTracking, ::testing::Values("lm", "niccd"),
                         [](const auto& info) { return info.param; });

// The UR5 with a continuous base joint, turned from 2.9 to 3.4 rad across π, the other joints
// fixed: the tracked base joint comes out continuous (not wrapped to (−π, π]), every point on the
// path's own configuration.
TEST(ContinuousJointTracking, APathAcrossPiComesOutContinuous) {
  const Robot limited = test::ur_robot(test::ur5_geometry());
  std::vector<Joint> joints = limited.joints();
  joints[0].has_limits = false;
  joints[0].lower = -std::numeric_limits<double>::infinity();
  joints[0].upper = std::numeric_limits<double>::infinity();
  const Robot robot("ur5-continuous-base", joints, limited.home(), "m");
  ASSERT_TRUE(robot.joint(0).is_continuous());
  std::vector<TimedPose> path;
  std::vector<Eigen::VectorXd> truth;
  for (int k = 0; k <= 25; ++k) {
    Eigen::VectorXd q = Eigen::VectorXd::Constant(6, 0.3);
    q[0] = 2.9 + 0.02 * k;
    truth.push_back(q);
    path.push_back({0.01 * k, forward_kinematics(robot, q)});
  }
  const Solver solver = make_solver("lm");
  const Trajectory trajectory =
      solve_trajectory(robot, path, solver, restart_bound(), truth.front(), TrackingOptions{});
  EXPECT_EQ(trajectory.converged, 26);
  EXPECT_EQ(trajectory.jumps, 0);
  EXPECT_TRUE(trajectory.branch_changes.empty());
  for (std::size_t k = 0; k < truth.size(); ++k) {
    EXPECT_LT(largest_step(trajectory.points[k].q, truth[k]), 1e-6) << "point " << k;
  }
  EXPECT_GT(trajectory.points.back().q[0], std::numbers::pi);
}

// A stop requested while a path is tracked, by accept as it refuses the 10th point's warm start:
// the points before keep their solutions; that point's next attempt ends at once, and so does the
// one attempt of every later point, all with status stopped (accept is not called again).
TEST(StoppedTracking, ThePointInProgressAndEveryLaterOneAreStopped) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(robot.dof(), 0.3);
  const std::vector<TimedPose> path = line_from(robot, start, -Eigen::Vector3d::UnitZ(), 20.0, 40);
  std::stop_source stop;
  int accepted = 0;
  SearchHooks hooks;
  SolverOptions options = restart_bound();
  options.stop = stop.get_token();
  hooks.accept = [&](const Eigen::Ref<const Eigen::VectorXd>&) {
    if (++accepted < 10) return true;
    stop.request_stop();
    return false;
  };
  const Trajectory trajectory = solve_trajectory(robot, path, solver, options, start, {}, hooks);
  EXPECT_EQ(accepted, 10);
  ASSERT_EQ(trajectory.points.size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(trajectory.points[i].status, i < 9 ? SolveStatus::kConverged : SolveStatus::kStopped)
        << "point " << i;
  }
  EXPECT_EQ(trajectory.converged, 9);
}

}  // namespace
}  // namespace screwik
