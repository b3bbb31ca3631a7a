// What one solve returns: how it ended, the Θ it returns, the eq-77 errors of that Θ by screwik's
// own forward kinematics, and optionally a trace of every iteration.
#pragma once

#include <Eigen/Core>
#include <cstring>
#include <string>
#include <vector>

#include "screwik/pose_error.hpp"
#include "screwik/selection.hpp"

namespace screwik {

// kStopped: a stop token (RunOptions::stop, run_options.hpp) ended the run or the search. kRejected:
// candidates converged, but SearchHooks::accept or SolverOptions::consistency_limits refused them
// all.
enum class SolveStatus {
  kConverged,
  kIterationLimit,
  kTimeLimit,
  kLocalMinimum,
  kInvalidInput,
  kStopped,
  kRejected
};
// "converged", "iteration_limit", "time_limit", "local_minimum", "invalid_input", "stopped",
// "rejected".
const char* to_string(SolveStatus status);

// The kind of step an iteration took, as a label ("newton", "damped_gauss_newton", …). Each
// backend defines its own kinds as constants beside its options (e.g. screwik/backends/native.hpp),
// so a new backend adds kinds without touching the core. The label must have static storage; kinds
// compare by label text.
class StepKind {
 public:
  constexpr explicit StepKind(const char* label) : label_(label) {}
  constexpr const char* label() const { return label_; }
  friend bool operator==(StepKind a, StepKind b) { return std::strcmp(a.label_, b.label_) == 0; }

 private:
  const char* label_;
};

namespace steps {
inline constexpr StepKind kNone{"none"};    // the seed (iteration 0)
inline constexpr StepKind kOther{"other"};  // a step the backend does not classify
}  // namespace steps

inline const char* to_string(StepKind step) { return step.label(); }

struct TraceEntry {
  int iteration = 0;  // 0 is the seed
  double f = 0.0;
  double err_rot = 0.0;
  double err_pos = 0.0;
  double elapsed_us = 0.0;
  StepKind step = steps::kNone;
};

struct SolveResult {
  Eigen::VectorXd q;
  SolveStatus status = SolveStatus::kInvalidInput;
  std::string message;
  int iterations = 0;
  double f = 0.0;
  double err_rot = 0.0;  // Err_R of eq. 77 at q, by screwik's FK
  double err_pos = 0.0;  // Err_P of eq. 77 at q, model length units
  // The goal solved for, as its --goal name (to_string(GoalKind): "pose", "position", …), and
  // err_rot as that goal's own angle in radians (goal_angle, goal.hpp), both set where the
  // errors are measured; err_angle is NaN when err_rot is (no solution).
  std::string goal_label;
  double err_angle = 0.0;
  double elapsed_us = 0.0;
  std::string backend;  // the backend that produced q (in a chain: the one that succeeded)
  int restart = 0;      // the Solver's restart that produced q (0: the caller's seed)
  int restarts = 0;     // how many restarts the Solver made in all (0 for a single backend)
  Selection selected_by = Selection::kFirst;  // the Solver's criterion that chose q
  int solutions_seen = 0;  // distinct converged solutions seen (a single backend: 1 or 0)
  int posture_steps = 0;   // the Solver's posture steps kept (SolverOptions::posture)
  // Converged candidates the Solver refused: by SearchHooks::accept, and by
  // SolverOptions::consistency_limits (tested first, so a candidate counts once).
  int rejected_by_accept = 0;
  int rejected_by_limits = 0;
  std::vector<TraceEntry> trace;

  bool converged() const { return status == SolveStatus::kConverged; }
  // One line: status, errors, iterations, time.
  std::string brief_report() const;
};

// One distinct converged solution of Solver::solve_all, with its eq-77 errors.
struct Solution {
  Eigen::VectorXd q;
  double err_rot = 0.0;
  double err_pos = 0.0;
};

}  // namespace screwik
