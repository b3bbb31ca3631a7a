#include "screwik/backend.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "screwik/error.hpp"
#include "screwik/product_of_exponentials.hpp"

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
  }
  return "invalid_input";
}

const char* to_string(StepKind step) {
  switch (step) {
    case StepKind::kNone:
      return "none";
    case StepKind::kNewton:
      return "newton";
    case StepKind::kIccd:
      return "iccd";
    case StepKind::kCcd:
      return "ccd";
    case StepKind::kRescaledIccd:
      return "rescaled_iccd";
    case StepKind::kHalfTurn:
      return "half_turn";
    case StepKind::kJacobianPseudoinverse:
      return "jacobian_pinv";
    case StepKind::kDampedGaussNewton:
      return "damped_gauss_newton";
    case StepKind::kRejected:
      return "rejected";
    case StepKind::kOther:
      return "other";
  }
  return "other";
}

std::string SolveResult::brief_report() const {
  char line[256];
  std::snprintf(line, sizeof line, "%s: %s after %d iterations, Err_R %.3g, Err_P %.3g, %.1f us",
                backend.c_str(), to_string(status), iterations, err_rot, err_pos, elapsed_us);
  std::string out = line;
  if (!message.empty()) out += " (" + message + ")";
  return out;
}

void Backend::check_settings(const std::map<std::string, std::string>& settings) const {
  Settings(name(), settings).allow_only({});
}

SolveResult Backend::solve(const Objective& objective, const Eigen::VectorXd& seed,
                           const SolveOptions& options) const {
  SolveResult result;
  auto workspace = make_workspace(objective.robot());
  solve(objective, seed, options, *workspace, result);
  return result;
}

void Settings::allow_only(std::initializer_list<const char*> known) const {
  for (const auto& [key, value] : settings_) {
    bool found = false;
    for (const char* k : known) found = found || key == k;
    if (found) continue;
    std::string message = "backend '" + backend_ + "' has no setting '" + key + "'";
    if (known.size() == 0) {
      message += " (it takes no settings)";
    } else {
      message += " (known:";
      for (const char* k : known) message += std::string(" ") + k;
      message += ")";
    }
    throw InputError(message);
  }
}

// A linear scan compares with the C string in place: map::find(const char*) would build a
// std::string per lookup, which allocates for keys over 15 characters, on every solve.
const std::string* Settings::find(const char* key) const {
  for (const auto& [name, value] : settings_) {
    if (name == key) return &value;
  }
  return nullptr;
}

double Settings::number(const char* key, double fallback) const {
  const std::string* it = find(key);
  if (it == nullptr) return fallback;
  char* end = nullptr;
  const double value = std::strtod(it->c_str(), &end);
  if (end == it->c_str() || *end != '\0' || !std::isfinite(value)) {
    throw InputError("backend '" + backend_ + "': setting '" + key + "' must be a number, got '" +
                     *it + "'");
  }
  return value;
}

int Settings::integer(const char* key, int fallback) const {
  const std::string* it = find(key);
  if (it == nullptr) return fallback;
  char* end = nullptr;
  const long value = std::strtol(it->c_str(), &end, 10);
  if (end == it->c_str() || *end != '\0') {
    throw InputError("backend '" + backend_ + "': setting '" + key + "' must be an integer, got '" +
                     *it + "'");
  }
  return static_cast<int>(value);
}

std::string Settings::text(const char* key, const std::string& fallback) const {
  const std::string* it = find(key);
  return it == nullptr ? fallback : *it;
}

SolveMonitor::SolveMonitor(const Objective& objective, const SolveOptions& options,
                           SolveResult& result)
    : objective_(objective),
      options_(options),
      result_(result),
      start_(Clock::now()),
      tol_rot_(options.tol_rot),
      tol_pos_(options.position_tolerance(objective.robot())) {
  if (options.time_budget_ms) {
    deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double, std::milli>(*options.time_budget_ms));
  }
  result_.trace.clear();
  result_.message.clear();
  result_.iterations = 0;
}

bool SolveMonitor::accept_seed(const Eigen::VectorXd& seed) {
  const Robot& robot = objective_.robot();
  if (seed.size() != robot.dof()) {
    std::ostringstream out;
    out << "seed has " << seed.size() << " values, robot '" << robot.name() << "' has "
        << robot.dof() << " joints";
    fail(SolveStatus::kInvalidInput, out.str());
    return false;
  }
  if (!seed.allFinite()) {
    fail(SolveStatus::kInvalidInput, "seed contains NaN or infinity");
    return false;
  }
  if (!(tol_rot_ >= 0.0) || !(tol_pos_ >= 0.0) || options_.max_iterations < 0) {
    fail(SolveStatus::kInvalidInput, "tolerances must be >= 0 and max_iterations >= 0");
    return false;
  }
  return true;
}

bool SolveMonitor::converged(const PoseError& error) const {
  if (tol_rot_ == 0.0 && tol_pos_ == 0.0) return false;
  return error.rotation <= tol_rot_ && error.position <= tol_pos_;
}

bool SolveMonitor::out_of_time() const { return deadline_ && Clock::now() >= *deadline_; }

double SolveMonitor::elapsed_us() const {
  return std::chrono::duration<double, std::micro>(Clock::now() - start_).count();
}

void SolveMonitor::record(int iteration, double f, const PoseError& error, StepKind step) {
  if (!options_.record_trace) return;
  result_.trace.push_back({iteration, f, error.rotation, error.position, elapsed_us(), step});
}

void SolveMonitor::finish(const Eigen::VectorXd& q, int iterations, SolveStatus status,
                          Workspace& ws, const char* message) {
  const Robot& robot = objective_.robot();
  result_.q = q;
  forward_kinematics(robot, result_.q, ws);
  const PoseError error = objective_.pose_error(ws);
  result_.f = objective_.value(ws);
  result_.err_rot = error.rotation;
  result_.err_pos = error.position;
  result_.iterations = iterations;
  result_.status = status;
  result_.message = message;
  if (status == SolveStatus::kConverged && !robot.within_limits(result_.q)) {
    result_.status = SolveStatus::kLocalMinimum;
    result_.message = "solution outside the joint limits";
  } else if (status == SolveStatus::kConverged && !converged(error)) {
    result_.status = SolveStatus::kLocalMinimum;
    result_.message = "backend claimed convergence but the pose error is above tolerance";
  }
  result_.elapsed_us = elapsed_us();
}

namespace {

bool lambda_is_valid(const SolveOptions& options) {
  return !options.lambda || (std::isfinite(*options.lambda) && *options.lambda > 0.0);
}

}  // namespace

Objective objective_with_options(const Objective& given, const SolveOptions& options) {
  return options.lambda && lambda_is_valid(options) ? given.with_lambda(*options.lambda) : given;
}

bool SolveMonitor::accept_seed_and_lambda(const Eigen::VectorXd& seed) {
  if (!accept_seed(seed)) return false;
  if (!lambda_is_valid(options_)) {
    fail(SolveStatus::kInvalidInput, "lambda must be a finite number > 0");
    return false;
  }
  return true;
}

void SolveMonitor::reject_workspace(const std::string& backend) {
  fail(SolveStatus::kInvalidInput, "the workspace was not made by backend '" + backend +
                                       "' for a robot with " +
                                       std::to_string(objective_.robot().dof()) + " joints");
}

void SolveMonitor::fail(SolveStatus status, const std::string& message) {
  result_.status = status;
  result_.message = message;
  result_.elapsed_us = elapsed_us();
  result_.f = std::numeric_limits<double>::quiet_NaN();
  result_.err_rot = result_.err_pos = std::numeric_limits<double>::quiet_NaN();
}

}  // namespace screwik
