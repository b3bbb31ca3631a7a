// The one interface every optimisation backend implements: given the objective (robot + target
// pose), a seed Θ₀ and options, return a result. Backends are const and hold no mutable state;
// a solve writes only into a BackendWorkspace made by the same backend for the same robot, so any
// number of threads can solve at once, each with its own workspace.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "screwik/error.hpp"
#include "screwik/objective.hpp"
#include "screwik/robot.hpp"

namespace screwik {

enum class SolveStatus { kConverged, kIterationLimit, kTimeLimit, kLocalMinimum, kInvalidInput };
// "converged", "iteration_limit", "time_limit", "local_minimum", "invalid_input".
const char* to_string(SolveStatus status);

// Which kind of step an iteration took (for the paper's Figure 9 and the traces).
// kHalfTurn is NICCD's escape where λ-rescaling no longer moves; kDampedGaussNewton is lm's
// accepted step; kRejected a trial step that did not lower f (Θ kept).
enum class StepKind {
  kNone,
  kNewton,
  kIccd,
  kCcd,
  kRescaledIccd,
  kHalfTurn,
  kJacobianPseudoinverse,
  kDampedGaussNewton,
  kRejected,
  kOther
};
// "none", "newton", "iccd", "ccd", "rescaled_iccd", "half_turn", "jacobian_pinv",
// "damped_gauss_newton", "rejected", "other".
const char* to_string(StepKind step);

struct TraceEntry {
  int iteration = 0;  // 0 is the seed
  double f = 0.0;
  double err_rot = 0.0;
  double err_pos = 0.0;
  double elapsed_us = 0.0;
  StepKind step = StepKind::kNone;
};

struct SolveOptions {
  // Convergence is Err_R ≤ tol_rot and Err_P ≤ tol_pos (paper eq. 77, computed by screwik's FK).
  // A tolerance of 0 means "run to the iteration limit".
  double tol_rot = 1e-9;
  // In model length units; unset means 1e-9·L (Robot::length_scale()).
  std::optional<double> tol_pos;
  // Each backend's outer iteration (documented per backend).
  int max_iterations = 100;
  // Wall-clock budget for one solve; unset means none.
  std::optional<double> time_budget_ms;
  // Overrides the objective's λ (eq. 22); unset keeps it.
  std::optional<double> lambda;
  // Record a TraceEntry per iteration in SolveResult::trace.
  bool record_trace = false;
  // Backend-specific settings; each backend rejects keys it does not know.
  std::map<std::string, std::string> settings;

  double position_tolerance(const Robot& robot) const {
    return tol_pos.value_or(1e-9 * robot.length_scale());
  }
};

struct SolveResult {
  Eigen::VectorXd q;
  SolveStatus status = SolveStatus::kInvalidInput;
  std::string message;
  int iterations = 0;
  double f = 0.0;
  double err_rot = 0.0;
  double err_pos = 0.0;
  double elapsed_us = 0.0;
  std::string backend;  // the backend that produced q (in a chain: the one that succeeded)
  int restart = 0;      // the Solver's restart that produced q (0: the caller's seed)
  int restarts = 0;     // how many restarts the Solver made in all (0 for a single backend)
  std::vector<TraceEntry> trace;

  bool converged() const { return status == SolveStatus::kConverged; }
  // One line: status, errors, iterations, time.
  std::string brief_report() const;
};

// Base of each backend's scratch space (which holds a core Workspace among its own temporaries).
class BackendWorkspace {
 public:
  virtual ~BackendWorkspace() = default;
};

class Backend {
 public:
  virtual ~Backend() = default;

  virtual std::string name() const = 0;
  virtual std::string description() const = 0;

  // Throws InputError when the backend cannot handle this robot (e.g. a joint type it lacks).
  virtual void check_robot(const Robot& robot) const { (void)robot; }
  // Throws InputError naming the backend and the key for an unknown or malformed setting.
  virtual void check_settings(const std::map<std::string, std::string>& settings) const;

  virtual std::unique_ptr<BackendWorkspace> make_workspace(const Robot& robot) const = 0;

  // Solves from `seed`. Never throws on bad input: a seed of the wrong size or with NaN, or a bad
  // setting, comes back as SolveStatus::kInvalidInput with a message.
  virtual void solve(const Objective& objective, const Eigen::VectorXd& seed,
                     const SolveOptions& options, BackendWorkspace& workspace,
                     SolveResult& result) const = 0;

  // Convenience: makes a workspace for this one solve.
  SolveResult solve(const Objective& objective, const Eigen::VectorXd& seed,
                    const SolveOptions& options = {}) const;
};

// Typed access to SolveOptions::settings for a backend that knows a fixed set of keys.
class Settings {
 public:
  Settings(const std::string& backend, const std::map<std::string, std::string>& settings)
      : backend_(backend), settings_(settings) {}
  // Throws InputError for a key not in `known`.
  void allow_only(std::initializer_list<const char*> known) const;
  double number(const char* key, double fallback) const;
  int integer(const char* key, int fallback) const;
  std::string text(const char* key, const std::string& fallback) const;

 private:
  const std::string* find(const char* key) const;

  const std::string& backend_;
  const std::map<std::string, std::string>& settings_;
};

// The objective of a solve: `given` with SolveOptions::lambda in place of its λ (eq. 22) when that
// λ is finite and > 0, else `given` itself (SolveMonitor::accept_seed_and_lambda then rejects it).
Objective objective_with_options(const Objective& given, const SolveOptions& options);

// Shared bookkeeping of one solve: the clock, the eq-77 convergence test, the trace and the
// final fields of the result. Every backend uses it, so every backend reports the same way.
class SolveMonitor {
 public:
  using Clock = std::chrono::steady_clock;

  SolveMonitor(const Objective& objective, const SolveOptions& options, SolveResult& result);

  // Checks the seed (size, finite); on failure fills the result as kInvalidInput and returns false.
  bool accept_seed(const Eigen::VectorXd& seed);
  // accept_seed, then SolveOptions::lambda (finite and > 0 when given), for backends whose
  // objective comes from objective_with_options.
  bool accept_seed_and_lambda(const Eigen::VectorXd& seed);
  // Calls read(), which parses the backend's settings; an InputError it throws fills the result
  // as kInvalidInput with the error's message, and accept_settings returns false.
  template <typename Read>
  bool accept_settings(Read&& read) {
    try {
      read();
      return true;
    } catch (const InputError& error) {
      fail(SolveStatus::kInvalidInput, error.what());
      return false;
    }
  }
  // `workspace` as the backend's own type W when it is one and `made_for_this(w)` says it was made
  // for this robot (and, where it matters, this backend); else nullptr, with the result filled
  // by reject_workspace.
  template <typename W, typename MadeForThis>
  W* accept_workspace(BackendWorkspace& workspace, const std::string& backend,
                      MadeForThis&& made_for_this) {
    auto* own = dynamic_cast<W*>(&workspace);
    if (own != nullptr && made_for_this(*own)) return own;
    reject_workspace(backend);
    return nullptr;
  }
  // Fills the result as kInvalidInput: the workspace was not made by `backend` for this robot.
  void reject_workspace(const std::string& backend);
  // Both tolerances met by these errors (never true when both tolerances are 0).
  bool converged(const PoseError& error) const;
  bool out_of_time() const;
  double elapsed_us() const;
  // Records iteration `iteration` (0 = the seed) in the trace, when tracing.
  void record(int iteration, double f, const PoseError& error, StepKind step);
  // Fills q, f, errors (from screwik's own FK of q), iterations, time and status. A q outside
  // the limits is never reported as converged.
  void finish(const Eigen::VectorXd& q, int iterations, SolveStatus status, Workspace& ws,
              const char* message = "");
  void fail(SolveStatus status, const std::string& message);

  double tol_rot() const { return tol_rot_; }
  double tol_pos() const { return tol_pos_; }

 private:
  const Objective& objective_;
  const SolveOptions& options_;
  SolveResult& result_;
  Clock::time_point start_;
  double tol_rot_, tol_pos_;
  std::optional<Clock::time_point> deadline_;
};

}  // namespace screwik
