// Inverse kinematics along a timed path of poses with warm starts: the solution at each pose
// seeds the next (the paper's Simulation IV), with a recovery when a warm start fails (restarts
// near the previous solution, then random restarts choosing the closest solution), then joint
// velocities and accelerations by finite differences, and the points where the solution jumps to
// another branch (docs/tracking.md).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "screwik/robot.hpp"
#include "screwik/solver.hpp"

namespace screwik {

// One pose of a path and the time it is to be reached at.
struct TimedPose {
  double t = 0.0;  // s
  Eigen::Matrix4d pose;
};

// How a point's solution was found: from the previous solution, from a seed drawn near it, or by
// the Solver's random restarts (closest to the previous solution); kNotSolved: no attempt was
// made, the path's budget being spent (TrackingOptions::path_budget_ms).
enum class TrackingPhase { kWarmStart, kNearRestart, kRandomRestart, kNotSolved };
// "warm_start", "near_restart", "random_restart", "not_solved".
const char* to_string(TrackingPhase phase);

struct TrajectoryPoint {
  TimedPose target;
  Eigen::Vector3d achieved_position;  // FK(q), to draw the achieved path beside the desired one
  Eigen::VectorXd q, velocity, acceleration;
  double err_rot = 0.0, err_pos = 0.0;
  SolveStatus status = SolveStatus::kInvalidInput;
  int iterations = 0;
  double solve_us = 0.0;
  bool jump = false;  // a joint moved more than the jump threshold since the previous point
  // The point converged on another branch than the last converged point's: a joint moved more
  // than the jump threshold from it, whichever phase found the solution.
  bool branch_change = false;
  TrackingPhase phase = TrackingPhase::kWarmStart;  // the phase that produced q
};

struct Trajectory {
  std::vector<TrajectoryPoint> points;
  int converged = 0;
  int jumps = 0;
  std::vector<int> branch_changes;  // the indices (from 0) of the points with branch_change
  double mean_solve_us = 0.0;
  double median_solve_us = 0.0;
};

// How a path is tracked. A step between consecutive points is a jump between solution branches
// when a revolute joint moves more than `jump_rad`, or a prismatic joint more than
// `jump_rad` × L / 2π (L: the robot's length scale, so 0.5 rad ↔ 8 % of the robot's size). Along a
// continuous path sampled at 100 Hz a real joint moves well under 0.05 rad per sample; a branch
// change moves by ~1 rad or more.
//
// Each point is first solved from the previous solution (the warm start, one run of the chain).
// When that does not converge within the jump threshold — a stall at a singularity, where the
// gradient along a joint vanishes — up to `near_restarts` seeds are drawn uniformly within
// ± near_radius_rad (prismatic: × L / 2π) of the previous solution, the k-th of them within
// k / near_restarts of that radius, and the first that converges within the jump threshold is
// taken. Only then does the Solver make its random restarts (SolverOptions::max_restarts) with the
// `closest` selection. A converged solution more than the jump threshold away is a branch change.
//
// Budgets: `point_budget_ms` bounds each point, all its attempts together (unset:
// SolverOptions::time_budget_ms; both unset: each attempt has the Solver's own budget); an attempt
// is begun only while the point's budget lasts, the warm start always. `path_budget_ms` (unset:
// none) bounds the whole path: a point reached after it is spent is not solved, and reports
// time_limit at the last converged solution (or the seed). Budgets follow time_budget_ms's rules.
struct TrackingOptions {
  double jump_rad = 0.5;
  int near_restarts = 20;
  double near_radius_rad = 0.3;
  std::optional<double> point_budget_ms;
  std::optional<double> path_budget_ms;

  // Empty when valid, else the first rule broken (option_check.hpp): jump_rad finite and > 0,
  // near_restarts ≥ 0, near_radius_rad finite and ≥ 0, set budgets ≥ 0 (infinity: none).
  std::string problem() const;
};

// Solves every pose of `path` in order, the first from `seed`, each next one from the last
// converged solution, as TrackingOptions says (the warm starts and near restarts run the chain once
// each, whatever options.select and options.max_restarts say). Every joint that spans a full turn
// is moved by whole turns to the value nearest the previous point (continuous joints without bound,
// limited ones within their limits), so the path's joint values are continuous and may leave
// (−π, π]. Velocities are central differences (one-sided at the ends) and accelerations second
// differences on the path's own (possibly non-uniform) times, the ends taking their neighbour's
// (a path of two poses has zero acceleration: a straight line has no second difference). Throws
// InputError for a path of fewer than two poses, with times that do not increase, a seed of the
// wrong size, or tracking options with a problem(). Every attempt
// is a Solver::solve with `hooks` (search.hpp), so a point's solution has passed `accept` and
// options.consistency_limits (around that attempt's seed); a point where every attempt was
// refused is not converged. A stop (options.stop) ends the attempt in progress and every point from
// there on makes a single attempt, which ends at once: those points have status stopped.
Trajectory solve_trajectory(const Robot& robot, const std::vector<TimedPose>& path,
                            const Solver& solver, const SolverOptions& options,
                            const Eigen::VectorXd& seed, const TrackingOptions& tracking,
                            const SearchHooks& hooks = {});

}  // namespace screwik
