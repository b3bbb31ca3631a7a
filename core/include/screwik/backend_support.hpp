// For backend authors, not for users: what a Backend's run() uses to report alike with every
// other backend (SolveMonitor), and to read its options struct from key=value settings once,
// when the backend is made (SettingsReader, resolve_options).
#pragma once

#include <chrono>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "screwik/backend.hpp"
#include "screwik/backend_options.hpp"
#include "screwik/deadline.hpp"
#include "screwik/error.hpp"
#include "screwik/pose_error.hpp"

namespace screwik {

// The clock, the deadline, the eq-77 convergence test and the trace of one run. Backend::solve
// makes one per solve and hands it to run().
class SolveMonitor {
 public:
  using Clock = std::chrono::steady_clock;

  SolveMonitor(const Objective& objective, const RunOptions& options, const Deadline& deadline,
               SolveResult& result);

  // Both tolerances met by these errors (never true when both tolerances are 0).
  bool converged(const PoseError& error) const;
  // True once the run's time budget is spent — but never on the run's first call, so that a
  // backend asking before each step makes one step even on a budget of 0.
  bool out_of_time();
  // True once a stop is requested (RunOptions::stop): the backend ends its run after the current
  // iteration (or its documented unit of work), and the run reports SolveStatus::kStopped.
  bool stop_requested() const { return options_.stop.stop_requested(); }
  double elapsed_us() const;
  // The end of the run's budget, for inner loops to test between their own steps.
  const Deadline& deadline() const { return deadline_; }
  // What is left of the budget in seconds (≥ 0), or nullopt without a budget.
  std::optional<double> remaining_seconds() const { return deadline_.remaining_seconds(); }
  // Records iteration `iteration` (0 = the seed) in the trace, when tracing.
  void record(int iteration, double f, const PoseError& error, StepKind step);

  double tol_rot() const { return tol_rot_; }
  double tol_pos() const { return tol_pos_; }
  // Both tolerances 0: the run goes to its iteration limit, with no early stop.
  bool runs_to_iteration_limit() const { return tol_rot_ == 0.0 && tol_pos_ == 0.0; }

  // --- Used by Backend::solve. ---
  // Empty when the seed and the options (RunOptions::problem) can be solved with, else why not.
  std::string check(const Eigen::VectorXd& seed) const;
  // Fills q, f, errors (from screwik's own FK of q), iterations, time and status. A q outside
  // the limits or above the tolerances is never reported as converged; a run that did not
  // converge once a stop was requested is reported as kStopped, whatever the backend said.
  void finish(const Eigen::VectorXd& q, const RunEnd& end, Workspace& ws);
  // A solve that could not run: the status and why, q (robot.dof() entries) and the errors NaN.
  void fail(SolveStatus status, std::string_view message);

 private:
  const Objective& objective_;
  const RunOptions& options_;
  SolveResult& result_;
  Clock::time_point start_;
  double tol_rot_, tol_pos_;
  Deadline deadline_;
  bool asked_ = false;
};

// Reads key=value settings into the fields of an options struct. Each call names one field; a
// value that does not parse is an InputError naming the backend, the key and the value, and
// finish() rejects every key that no call named, listing the known ones.
class SettingsReader {
 public:
  SettingsReader(std::string backend, const BackendSettings& settings)
      : backend_(std::move(backend)), settings_(settings) {}

  void number(const char* key, double& field);                 // finite
  void number(const char* key, std::optional<double>& field);  // finite; unset when absent
  void integer(const char* key, int& field);                   // within int's range
  template <class E>
  void choice(const char* key, E& field, std::initializer_list<std::pair<const char*, E>> choices) {
    const std::string* value = take(key);
    if (value == nullptr) return;
    std::string known;
    for (const auto& [label, choice] : choices) {
      if (*value == label) {
        field = choice;
        return;
      }
      known += (known.empty() ? "'" : " or '") + std::string(label) + "'";
    }
    throw InputError("backend '" + backend_ + "': setting '" + key + "' is " + known + ", got '" +
                     *value + "'");
  }
  void finish() const;

 private:
  const std::string* take(const char* key);

  std::string backend_;
  const BackendSettings& settings_;
  std::vector<std::string> known_;
};

// The options a backend is made with: the typed struct given in `options`, or T's defaults with
// `options`' settings applied by read(reader, t). Throws InputError when `options` holds another
// type, or a setting is unknown or malformed. `type_name` names T in that message.
template <class T, class Read>
T resolve_options(const BackendInfo& info, const BackendOptions& options, const char* type_name,
                  Read&& read) {
  if (options.typed().has_value()) {
    if (const T* typed = std::any_cast<T>(&options.typed())) return *typed;
    throw InputError("backend '" + info.name + "' takes " + type_name +
                     " (or key=value settings); it was given options of another type");
  }
  T out;
  SettingsReader reader(info.name, options.settings());
  read(reader, out);
  reader.finish();
  return out;
}

// Throws InputError "backend 'b': PROBLEM" unless `problem` (a typed options' problem(),
// option_check.hpp) is empty: what a backend's constructor calls on the options it resolved.
void require_valid_options(const std::string& backend, const std::string& problem);

}  // namespace screwik
