#include "screwik/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "screwik/error.hpp"
#include "screwik/objective.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/workspace.hpp"

namespace screwik {
namespace {

// First and second derivatives of q(t) at every point, from the neighbours' values and times.
void differentiate(std::vector<TrajectoryPoint>& points) {
  const std::size_t n = points.size();
  auto q = [&](std::size_t i) -> const Eigen::VectorXd& { return points[i].q; };
  auto t = [&](std::size_t i) { return points[i].target.t; };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t before = i == 0 ? 0 : i - 1;
    const std::size_t after = i + 1 == n ? n - 1 : i + 1;
    points[i].velocity = (q(after) - q(before)) / (t(after) - t(before));
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t(i) - t(i - 1), h1 = t(i + 1) - t(i);
    points[i].acceleration = 2.0 * ((q(i + 1) - q(i)) / h1 - (q(i) - q(i - 1)) / h0) / (h0 + h1);
  }
  // At the ends the second difference needs a neighbour that is not there: take the next one's.
  points.front().acceleration = points[std::min<std::size_t>(1, n - 1)].acceleration;
  points.back().acceleration = points[n >= 2 ? n - 2 : 0].acceleration;
}

bool is_jump(const Robot& robot, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
             const JumpThreshold& threshold) {
  for (int j = 0; j < robot.dof(); ++j) {
    const double bound = robot.joint(j).is_revolute()
                             ? threshold.jump_rad
                             : threshold.jump_rad * robot.length_scale() / (2.0 * std::numbers::pi);
    if (std::abs(to[j] - from[j]) > bound) return true;
  }
  return false;
}

}  // namespace

Trajectory solve_trajectory(const Robot& robot, const std::vector<TimedPose>& path,
                            const Solver& solver, const SolverOptions& options,
                            const Eigen::VectorXd& seed, const JumpThreshold& threshold) {
  if (path.size() < 2) {
    throw InputError("a trajectory needs at least two poses, got " + std::to_string(path.size()));
  }
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!(path[i].t > path[i - 1].t)) {
      throw InputError("trajectory pose " + std::to_string(i + 1) +
                       ": times must increase strictly, got t = " + std::to_string(path[i].t) +
                       " after " + std::to_string(path[i - 1].t));
    }
  }
  Trajectory trajectory;
  trajectory.points.reserve(path.size());
  const std::unique_ptr<Solver::Workspace> workspace = solver.make_workspace(robot);
  Workspace fk(robot);
  SolveResult result;
  Eigen::VectorXd previous = seed;
  for (const TimedPose& target : path) {
    const Objective objective(robot, target.pose);
    solver.solve(objective, previous, options, *workspace, result);
    TrajectoryPoint point;
    point.target = target;
    point.q = result.q;
    const Eigen::Matrix4d& achieved = forward_kinematics(robot, result.q, fk);
    point.achieved_position = achieved.topRightCorner<3, 1>();
    const PoseError error = pose_error(achieved, target.pose);
    point.err_rot = error.rotation;
    point.err_pos = error.position;
    point.status = result.status;
    point.iterations = result.iterations;
    point.solve_us = result.elapsed_us;
    point.jump = !trajectory.points.empty() && is_jump(robot, previous, result.q, threshold);
    trajectory.converged += result.converged();
    trajectory.jumps += point.jump;
    previous = result.q;
    trajectory.points.push_back(std::move(point));
  }
  differentiate(trajectory.points);

  std::vector<double> times;
  for (const TrajectoryPoint& point : trajectory.points) times.push_back(point.solve_us);
  double sum = 0.0;
  for (double time : times) sum += time;
  trajectory.mean_solve_us = sum / static_cast<double>(times.size());
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  trajectory.median_solve_us = times[times.size() / 2];
  return trajectory;
}

}  // namespace screwik
