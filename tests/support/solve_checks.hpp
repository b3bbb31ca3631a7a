// The checks the backend tests apply to a result: screwik's own FK of the returned Θ, never the
// backend's claim, against the standard tolerance of docs/benchmark.md.
#pragma once

#include <limits>

#include "screwik/backend.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/solver.hpp"

namespace screwik::test {

// The standard tolerance of docs/benchmark.md for the paper's models (mm).
inline RunOptions standard_options(int max_iterations) {
  RunOptions options;
  options.tol_rot = 1e-5;
  options.tol_pos = 0.01;
  options.max_iterations = max_iterations;
  return options;
}

// Tolerances of 0: a run ends at its iteration limit (or by a stop), never earlier.
inline RunOptions to_the_iteration_limit(int max_iterations) {
  RunOptions options = standard_options(max_iterations);
  options.tol_rot = 0.0;
  options.tol_pos = 0.0;
  return options;
}

// The pose with its position 100 times as far from the base: out of reach.
inline Eigen::Matrix4d out_of_reach(Eigen::Matrix4d pose) {
  pose.topRightCorner<3, 1>() *= 100.0;
  return pose;
}

// Whether FK of the returned Θ reaches the objective's goal within the tolerances, by the goal's
// own measures (limits not checked).
inline bool reaches_pose(const Objective& objective, const SolveResult& result,
                         const RunOptions& options) {
  const Robot& robot = objective.robot();
  const PoseError error = objective.goal().error(forward_kinematics(robot, result.q));
  return error.rotation <= options.tol_rot && error.position <= options.position_tolerance(robot);
}

// Whether FK of the returned Θ reaches the target within the tolerances and the limits.
inline bool reaches(const Objective& objective, const SolveResult& result,
                    const RunOptions& options) {
  return objective.robot().within_limits(result.q) && reaches_pose(objective, result, options);
}

// A Solver's search bounded by `restarts` alone (no time budget): reproducible.
inline SolverOptions search_options(Selection select, int restarts) {
  SolverOptions options;
  options.select = select;
  options.time_budget_ms = std::numeric_limits<double>::infinity();
  options.max_restarts = restarts;
  return options;
}

}  // namespace screwik::test
