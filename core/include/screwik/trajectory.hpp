// Inverse kinematics along a timed path of poses with warm starts: the solution at each pose
// seeds the next (the paper's Simulation IV), then joint velocities and accelerations by finite
// differences, and the points where the solution jumps to another branch.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "screwik/robot.hpp"
#include "screwik/solver.hpp"

namespace screwik {

// One pose of a path and the time it is to be reached at.
struct TimedPose {
  double t = 0.0;  // s
  Eigen::Matrix4d pose;
};

struct TrajectoryPoint {
  TimedPose target;
  Eigen::Vector3d achieved_position;  // FK(q), to draw the achieved path beside the desired one
  Eigen::VectorXd q, velocity, acceleration;
  double err_rot = 0.0, err_pos = 0.0;
  SolveStatus status = SolveStatus::kInvalidInput;
  int iterations = 0;
  double solve_us = 0.0;
  bool jump = false;  // a joint moved more than the jump threshold since the previous point
};

struct Trajectory {
  std::vector<TrajectoryPoint> points;
  int converged = 0;
  int jumps = 0;
  double mean_solve_us = 0.0;
  double median_solve_us = 0.0;
};

// A step between consecutive points is a jump between solution branches when a revolute joint
// moves more than `jump_rad`, or a prismatic joint more than `jump_rad` × L / 2π (L: the robot's
// length scale, so 0.5 rad ↔ 8 % of the robot's size). Along a continuous path sampled at
// 100 Hz a real joint moves well under 0.05 rad per sample; a branch change moves by ~1 rad or
// more.
struct JumpThreshold {
  double jump_rad = 0.5;
};

// Solves every pose of `path` in order, the first from `seed`, each next one from the previous
// solution. Velocities are central differences (one-sided at the ends) and accelerations second
// differences on the path's own (possibly non-uniform) times. Throws InputError for a path of
// fewer than two poses or with times that do not increase.
Trajectory solve_trajectory(const Robot& robot, const std::vector<TimedPose>& path,
                            const Solver& solver, const SolverOptions& options,
                            const Eigen::VectorXd& seed, const JumpThreshold& threshold);

}  // namespace screwik
