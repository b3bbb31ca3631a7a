#include "screwik/backend.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "screwik/backend_support.hpp"
#include "screwik/error.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/verification.hpp"

namespace screwik {

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kIterationLimit:
      return "iteration_limit";
    case SolveStatus::kTimeLimit:
      return "time_limit";
    case SolveStatus::kLocalMinimum:
      return "local_minimum";
    case SolveStatus::kInvalidInput:
      return "invalid_input";
    case SolveStatus::kStopped:
      return "stopped";
    case SolveStatus::kRejected:
      return "rejected";
  }
  return "invalid_input";
}

std::string SolveResult::brief_report() const {
  char line[256];
  std::snprintf(line, sizeof line, "%s: %s after %d iterations, Err_R %.3g, Err_P %.3g, %.1f us",
                backend.c_str(), to_string(status), iterations, err_rot, err_pos, elapsed_us);
  std::string out = line;
  if (!message.empty()) out += " (" + message + ")";
  return out;
}

BackendWorkspace::BackendWorkspace(const Robot& robot)
    : kinematics(robot), robot_name_(robot.name()), robot_fingerprint_(robot.fingerprint()) {}

std::unique_ptr<BackendWorkspace> Backend::make_workspace(const Robot& robot) const {
  check_robot(robot);
  std::unique_ptr<BackendWorkspace> workspace = create_workspace(robot);
  workspace->backend_ = name();
  return workspace;
}

void Backend::solve(const Objective& objective, const Eigen::VectorXd& seed,
                    const RunOptions& options, BackendWorkspace& workspace,
                    SolveResult& result) const {
  solve(objective, seed, options, Deadline::after(Deadline::Clock::now(), options.time_budget_ms),
        workspace, result);
}

void Backend::solve(const Objective& objective, const Eigen::VectorXd& seed,
                    const RunOptions& options, const Deadline& deadline,
                    BackendWorkspace& workspace, SolveResult& result) const {
  SolveMonitor monitor(objective, options, deadline, result);
  result.backend = name();
  result.restart = 0;
  result.restarts = 0;
  result.selected_by = Selection::kFirst;
  result.solutions_seen = 0;
  const Robot& robot = objective.robot();
  if (const std::string problem = monitor.check(seed); !problem.empty()) {
    monitor.fail(SolveStatus::kInvalidInput, problem);
    return;
  }
  if (workspace.backend() != name() || workspace.robot_fingerprint() != robot.fingerprint()) {
    monitor.fail(SolveStatus::kInvalidInput,
                 "the workspace was made by backend '" + workspace.backend() + "' for robot '" +
                     workspace.robot_name() + "'; this solve needs one made by backend '" + name() +
                     "' for robot '" + robot.name() +
                     "' (make one per robot: robots are told apart by content, not by name)");
    return;
  }
  if (const std::string problem = goal_problem(objective.goal().kind()); !problem.empty()) {
    monitor.fail(SolveStatus::kInvalidInput, problem);
    return;
  }
  result.q.resize(robot.dof());
  RunEnd end;
  try {
    end = run(objective, seed, options, workspace, monitor, result.q);
  } catch (const InputError& error) {
    monitor.fail(SolveStatus::kInvalidInput, error.what());
    return;
  }
  if (end.status == SolveStatus::kInvalidInput) {
    monitor.fail(end.status, end.message);
    return;
  }
  normalize(robot, result.q);
  monitor.finish(result.q, end, workspace.kinematics);
  result.solutions_seen = result.converged() ? 1 : 0;
}

SolveResult Backend::solve(const Objective& objective, const Eigen::VectorXd& seed,
                           const RunOptions& options) const {
  SolveResult result;
  auto workspace = make_workspace(objective.robot());
  solve(objective, seed, options, *workspace, result);
  return result;
}

SolveMonitor::SolveMonitor(const Objective& objective, const RunOptions& options,
                           const Deadline& deadline, SolveResult& result)
    : objective_(objective),
      options_(options),
      result_(result),
      start_(Clock::now()),
      tol_rot_(options.tol_rot),
      tol_pos_(options.position_tolerance(objective.robot())),
      deadline_(deadline) {
  result_.trace.clear();
  result_.message.clear();
  result_.iterations = 0;
}

std::string SolveMonitor::check(const Eigen::VectorXd& seed) const {
  const Robot& robot = objective_.robot();
  if (seed.size() != robot.dof()) {
    std::ostringstream out;
    out << "seed has " << seed.size() << " values, robot '" << robot.name() << "' has "
        << robot.dof() << " joints";
    return out.str();
  }
  if (!seed.allFinite()) return "seed contains NaN or infinity";
  return options_.problem();
}

bool SolveMonitor::converged(const PoseError& error) const {
  if (runs_to_iteration_limit()) return false;
  return error.rotation <= tol_rot_ && error.position <= tol_pos_;
}

bool SolveMonitor::out_of_time() {
  const bool first = !asked_;
  asked_ = true;
  return !first && deadline_.passed();
}

double SolveMonitor::elapsed_us() const {
  return std::chrono::duration<double, std::micro>(Clock::now() - start_).count();
}

void SolveMonitor::record(int iteration, double f, const PoseError& error, StepKind step) {
  if (!options_.record_trace) return;
  result_.trace.push_back({iteration, f, error.rotation, error.position, elapsed_us(), step});
}

void SolveMonitor::finish(const Eigen::VectorXd& q, const RunEnd& end, Workspace& ws) {
  const Verification verification =
      verify(objective_.robot(), objective_.goal(), q, {tol_rot_, tol_pos_}, ws);
  const PoseError& error = verification.error;
  result_.f = objective_.value(ws);
  result_.err_rot = error.rotation;
  result_.err_pos = error.position;
  result_.goal_label = to_string(objective_.goal().kind());
  result_.err_angle = goal_angle(objective_.goal().kind(), error.rotation);
  result_.iterations = end.iterations;
  result_.status = end.status;
  result_.message = end.message;
  if (end.status == SolveStatus::kConverged && !verification.within_limits) {
    result_.status = SolveStatus::kLocalMinimum;
    result_.message = "solution outside the joint limits";
  } else if (end.status == SolveStatus::kConverged && !converged(error)) {
    result_.status = SolveStatus::kLocalMinimum;
    result_.message = "backend claimed convergence but the " +
                      std::string(to_string(objective_.goal().kind())) +
                      " error is above tolerance";
  }
  if (result_.status != SolveStatus::kConverged && stop_requested()) {
    result_.status = SolveStatus::kStopped;
    result_.message = "stopped";
  }
  result_.elapsed_us = elapsed_us();
}

void SolveMonitor::fail(SolveStatus status, std::string_view message) {
  result_.status = status;
  result_.message = message;
  result_.elapsed_us = elapsed_us();
  result_.f = std::numeric_limits<double>::quiet_NaN();
  result_.err_rot = result_.err_pos = result_.err_angle = std::numeric_limits<double>::quiet_NaN();
  result_.goal_label = to_string(objective_.goal().kind());
  // No solution: q is NaN, as a batch reports one (never the uninitialised values of a run that
  // threw before writing q).
  result_.q.setConstant(objective_.robot().dof(), std::numeric_limits<double>::quiet_NaN());
}

const std::string* SettingsReader::take(const char* key) {
  known_.emplace_back(key);
  const auto it = settings_.find(key);
  return it == settings_.end() ? nullptr : &it->second;
}

void SettingsReader::number(const char* key, double& field) {
  const std::string* value = take(key);
  if (value == nullptr) return;
  char* end = nullptr;
  const double parsed = std::strtod(value->c_str(), &end);
  if (end == value->c_str() || *end != '\0' || !std::isfinite(parsed)) {
    throw InputError("backend '" + backend_ + "': setting '" + key +
                     "' must be a finite number, got '" + *value + "'");
  }
  field = parsed;
}

void SettingsReader::number(const char* key, std::optional<double>& field) {
  if (settings_.find(key) == settings_.end()) {
    take(key);
    return;
  }
  double value = 0.0;
  number(key, value);
  field = value;
}

void SettingsReader::integer(const char* key, int& field) {
  const std::string* value = take(key);
  if (value == nullptr) return;
  char* end = nullptr;
  errno = 0;
  const long long parsed = std::strtoll(value->c_str(), &end, 10);
  if (end == value->c_str() || *end != '\0' || errno == ERANGE ||
      parsed < std::numeric_limits<int>::min() || parsed > std::numeric_limits<int>::max()) {
    throw InputError("backend '" + backend_ + "': setting '" + key +
                     "' must be an integer within the range of int, got '" + *value + "'");
  }
  field = static_cast<int>(parsed);
}

void SettingsReader::finish() const {
  for (const auto& [key, value] : settings_) {
    bool found = false;
    for (const std::string& k : known_) found = found || key == k;
    if (found) continue;
    std::string message = "backend '" + backend_ + "' has no setting '" + key + "'";
    if (known_.empty()) {
      message += " (it takes no settings)";
    } else {
      message += " (known:";
      for (const std::string& k : known_) message += " " + k;
      message += ")";
    }
    throw InputError(message);
  }
}

void require_valid_options(const std::string& backend, const std::string& problem) {
  if (!problem.empty()) throw InputError("backend '" + backend + "': " + problem);
}

}  // namespace screwik
