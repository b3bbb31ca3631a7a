// The options of one backend run: one backend, from one seed. (The options of a whole solve —
// a chain of backends with restarts — are SolverOptions, solver.hpp, which extends these.)
#pragma once

#include <chrono>
#include <optional>
#include <stop_token>
#include <string>

#include "screwik/robot.hpp"

namespace screwik {

// Longer budgets (about 31.7 years) are no budget: a deadline that far cannot overflow the clock.
inline constexpr double kLongestBudgetMs = 1e12;

struct RunOptions {
  // Convergence is Err_R ≤ tol_rot and Err_P ≤ tol_pos (paper eq. 77, computed by screwik's FK).
  // Both 0 means "run to the iteration limit".
  double tol_rot = 1e-9;
  // In model length units; unset means 1e-9·L (Robot::length_scale()).
  std::optional<double> tol_pos;
  // The backend's outer iterations (what one is, is documented per backend); 0: the seed alone.
  int max_iterations = 100;
  // Wall-clock budget in ms; unset means none. 0 means one step (an iteration, or what the
  // backend documents as its unit of work); a budget above kLongestBudgetMs (infinity too) means
  // none. Backend::solve starts its Deadline (deadline.hpp) from it; a Solver starts one for the
  // whole solve and hands that same Deadline to every run.
  std::optional<double> time_budget_ms;
  // Record a TraceEntry per iteration in SolveResult::trace.
  bool record_trace = false;
  // A stop requested from any thread ends the run (a Solver: the whole search) with
  // SolveStatus::kStopped, keeping the best q found so far. Each backend honours it within its
  // own unit of work (SolveMonitor::stop_requested, backend_support.hpp): the native backends and
  // Ceres within one iteration, NLopt within one objective evaluation, KDL within one slice of at
  // most 50 iterations.
  std::stop_token stop;

  // time_budget_ms from a std::chrono duration.
  template <class Rep, class Period>
  void set_time_budget(std::chrono::duration<Rep, Period> budget) {
    time_budget_ms = std::chrono::duration<double, std::milli>(budget).count();
  }

  double position_tolerance(const Robot& robot) const {
    return tol_pos.value_or(1e-9 * robot.length_scale());
  }

  // Empty when valid, else the first rule broken (option_check.hpp): tol_rot and a set tol_pos
  // finite and ≥ 0, max_iterations ≥ 0, a set time_budget_ms ≥ 0 (infinity: none).
  std::string problem() const;
};

}  // namespace screwik
