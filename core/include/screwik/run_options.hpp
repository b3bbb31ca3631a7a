// The options of one backend run: one backend, from one seed. (The options of a whole solve —
// a chain of backends with restarts — are SolverOptions, solver.hpp.)
#pragma once

#include <optional>
#include <stop_token>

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
  // The backend's outer iterations (what one is, is documented per backend).
  int max_iterations = 100;
  // Wall-clock budget of this run in ms; unset means none. 0 means one step (an iteration, or
  // what the backend documents as its unit of work); a budget above kLongestBudgetMs means none.
  // NaN or negative is invalid input.
  std::optional<double> time_budget_ms;
  // Replaces the objective's λ (eq. 22); unset keeps it.
  std::optional<double> lambda;
  // Record a TraceEntry per iteration in SolveResult::trace.
  bool record_trace = false;
  // A stop requested from any thread ends the run with SolveStatus::kStopped, at the latest after
  // the backend's unit of work (SolveMonitor::stop_requested, backend_support.hpp;
  // SearchHooks::stop, search.hpp, says what each backend's unit is).
  std::stop_token stop;

  double position_tolerance(const Robot& robot) const {
    return tol_pos.value_or(1e-9 * robot.length_scale());
  }
};

}  // namespace screwik
