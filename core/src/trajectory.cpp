#include "screwik/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <utility>

#include "screwik/configuration_sampler.hpp"
#include "screwik/deadline.hpp"
#include "screwik/error.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/objective.hpp"
#include "screwik/option_check.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/workspace.hpp"

namespace screwik {
namespace {

// First and second derivatives of q(t) at every point, from the neighbours' values and times
// (n >= 2 points, as solve_trajectory requires).
void differentiate(std::vector<TrajectoryPoint>& points) {
  const std::size_t n = points.size();
  auto q = [&](std::size_t i) -> const Eigen::VectorXd& { return points[i].q; };
  auto t = [&](std::size_t i) { return points[i].target.t; };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t before = i == 0 ? 0 : i - 1;
    const std::size_t after = i + 1 == n ? n - 1 : i + 1;
    points[i].velocity = (q(after) - q(before)) / (t(after) - t(before));
  }
  if (n < 3) {
    // Two points make a straight line in joint space: there is no second difference to take.
    for (TrajectoryPoint& point : points) point.acceleration = Eigen::VectorXd::Zero(q(0).size());
    return;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t(i) - t(i - 1), h1 = t(i + 1) - t(i);
    points[i].acceleration = 2.0 * ((q(i + 1) - q(i)) / h1 - (q(i) - q(i - 1)) / h0) / (h0 + h1);
  }
  // At the ends the second difference needs a neighbour that is not there: take the next one's.
  points.front().acceleration = points[1].acceleration;
  points.back().acceleration = points[n - 2].acceleration;
}

bool is_jump(const Robot& robot, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
             double jump_rad) {
  for (int j = 0; j < robot.dof(); ++j) {
    const double bound = robot.joint(j).is_revolute()
                             ? jump_rad
                             : jump_rad * robot.length_scale() / (2.0 * std::numbers::pi);
    if (std::abs(to[j] - from[j]) > bound) return true;
  }
  return false;
}

// The solves of one path, with their workspace and options, reused from point to point.
class Tracker {
 public:
  Tracker(const Robot& robot, const Solver& solver, const SolverOptions& options,
          const TrackingOptions& tracking, const SearchHooks& hooks)
      : robot_(robot),
        solver_(solver),
        hooks_(hooks),
        once_(options),
        search_(options),
        tracking_(tracking),
        workspace_(solver.make_workspace(robot)),
        sampler_(options.random_seed),
        near_seed_(robot.dof()) {
    once_.max_restarts = 0;
    once_.select = Selection::kFirst;
    search_.select = Selection::kClosest;
  }

  // Solves `target` from `previous` (the last converged solution) into `result`, its q unwrapped
  // toward `previous`. With `continuing`, a converged solution counts only within the jump
  // threshold of `previous` until the random restarts; without (the first point), any does.
  // Returns the phase that produced the result; iterations and time add up every attempt. An
  // attempt that a stop ended is the result, and no further attempt is made.
  TrackingPhase track(const Objective& objective, const Eigen::VectorXd& previous, bool continuing,
                      const Deadline& point_deadline, SolveResult& result) {
    const auto accepted = [&](SolveResult& attempt) {
      unwrap_toward(robot_, attempt.q, previous);
      return attempt.converged() &&
             !(continuing && is_jump(robot_, previous, attempt.q, tracking_.jump_rad));
    };
    solver_.solve(objective, previous, once_, hooks_, point_deadline, *workspace_, result);
    if (result.status == SolveStatus::kInvalidInput || result.status == SolveStatus::kStopped ||
        accepted(result)) {
      return TrackingPhase::kWarmStart;
    }
    int iterations = result.iterations;
    double elapsed_us = result.elapsed_us;
    const auto total = [&](TrackingPhase phase) {
      result.iterations = iterations;
      result.elapsed_us = elapsed_us;
      return phase;
    };
    // The point's budget spent before it converged: what the warm start found, as time_limit.
    const auto out_of_time = [&] {
      if (!result.converged()) {
        result.status = SolveStatus::kTimeLimit;
        result.message = "the point's time budget was spent without reaching the tolerances";
      }
      return total(TrackingPhase::kWarmStart);
    };
    for (int k = 1; k <= tracking_.near_restarts; ++k) {
      if (point_deadline.passed()) return out_of_time();
      const double radius = tracking_.near_radius_rad * k / tracking_.near_restarts;
      for (int j = 0; j < robot_.dof(); ++j) {
        const Joint& joint = robot_.joint(j);
        const double scale =
            joint.is_revolute() ? 1.0 : robot_.length_scale() / (2.0 * std::numbers::pi);
        double value = previous[j] + (2.0 * sampler_.uniform() - 1.0) * radius * scale;
        if (joint.has_limits) value = std::clamp(value, joint.lower, joint.upper);
        near_seed_[j] = value;
      }
      solver_.solve(objective, near_seed_, once_, hooks_, point_deadline, *workspace_, attempt_);
      iterations += attempt_.iterations;
      elapsed_us += attempt_.elapsed_us;
      if (attempt_.status == SolveStatus::kStopped || accepted(attempt_)) {
        std::swap(result, attempt_);
        return total(TrackingPhase::kNearRestart);
      }
    }
    if (search_.max_restarts <= 0) return total(TrackingPhase::kWarmStart);
    if (point_deadline.passed()) return out_of_time();
    solver_.solve(objective, previous, search_, hooks_, point_deadline, *workspace_, attempt_);
    iterations += attempt_.iterations;
    elapsed_us += attempt_.elapsed_us;
    if (attempt_.status == SolveStatus::kStopped) {
      std::swap(result, attempt_);
      return total(TrackingPhase::kRandomRestart);
    }
    accepted(attempt_);
    // The closest solution of the search, unless the warm start's converged one is closer.
    if (attempt_.converged() &&
        (!result.converged() || configuration_distance(robot_, attempt_.q, previous) <
                                    configuration_distance(robot_, result.q, previous))) {
      std::swap(result, attempt_);
      return total(TrackingPhase::kRandomRestart);
    }
    return total(TrackingPhase::kWarmStart);
  }

 private:
  const Robot& robot_;
  const Solver& solver_;
  const SearchHooks& hooks_;
  SolverOptions once_, search_;
  TrackingOptions tracking_;
  std::unique_ptr<Solver::Workspace> workspace_;
  ConfigurationSampler sampler_;
  Eigen::VectorXd near_seed_;
  SolveResult attempt_;
};

}  // namespace

std::string TrackingOptions::problem() const {
  return OptionCheck()
      .require(is_finite_positive(jump_rad), "jump_rad", "a finite number > 0", jump_rad)
      .require(near_restarts >= 0, "near_restarts", "an integer >= 0", near_restarts)
      .require(is_finite_non_negative(near_radius_rad), "near_radius_rad", "a finite number >= 0",
               near_radius_rad)
      .require_if_set(point_budget_ms, point_budget_ms && is_budget(*point_budget_ms),
                      "point_budget_ms", ">= 0 (0: one step; inf: none)")
      .require_if_set(path_budget_ms, path_budget_ms && is_budget(*path_budget_ms),
                      "path_budget_ms", ">= 0 (inf: none)")
      .problem();
}

const char* to_string(TrackingPhase phase) {
  switch (phase) {
    case TrackingPhase::kWarmStart:
      return "warm_start";
    case TrackingPhase::kNearRestart:
      return "near_restart";
    case TrackingPhase::kRandomRestart:
      return "random_restart";
    case TrackingPhase::kNotSolved:
      return "not_solved";
  }
  return "unknown";
}

Trajectory solve_trajectory(const Robot& robot, const std::vector<TimedPose>& path,
                            const Solver& solver, const SolverOptions& options,
                            const Eigen::VectorXd& seed, const TrackingOptions& tracking,
                            const SearchHooks& hooks) {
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
  if (const std::string problem = tracking.problem(); !problem.empty()) {
    throw InputError("tracking: " + problem);
  }
  if (seed.size() != robot.dof()) {
    throw InputError("trajectory seed: " + std::to_string(seed.size()) + " values for a robot of " +
                     std::to_string(robot.dof()) + " joints");
  }
  Trajectory trajectory;
  trajectory.points.reserve(path.size());
  Tracker tracker(robot, solver, options, tracking, hooks);
  Workspace fk(robot);
  SolveResult result;
  Eigen::VectorXd converged = seed;  // the last converged solution (the seed before any)
  bool have_converged = false;
  using Clock = Deadline::Clock;
  const Deadline path_deadline = Deadline::after(Clock::now(), tracking.path_budget_ms);
  const std::optional<double> point_budget_ms =
      tracking.point_budget_ms ? tracking.point_budget_ms : options.time_budget_ms;
  for (const TimedPose& target : path) {
    const Objective objective(robot, target.pose);
    TrajectoryPoint point;
    if (path_deadline.passed()) {
      // Not solved: the robot holds its last converged solution.
      result.q = converged;
      point.phase = TrackingPhase::kNotSolved;
      result.status = SolveStatus::kTimeLimit;
      result.iterations = 0;
      result.elapsed_us = 0.0;
    } else {
      point.phase = tracker.track(
          objective, converged, have_converged,
          Deadline::earlier(path_deadline, Deadline::after(Clock::now(), point_budget_ms)), result);
    }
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
    point.jump = !trajectory.points.empty() &&
                 is_jump(robot, trajectory.points.back().q, result.q, tracking.jump_rad);
    if (result.converged()) {
      point.branch_change =
          have_converged && is_jump(robot, converged, result.q, tracking.jump_rad);
      converged = result.q;
      have_converged = true;
    }
    if (point.branch_change) {
      trajectory.branch_changes.push_back(static_cast<int>(trajectory.points.size()));
    }
    trajectory.converged += result.converged();
    trajectory.jumps += point.jump;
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
