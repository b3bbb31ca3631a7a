#include <ceres/iteration_callback.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "pose_residual.hpp"
#include "screwik/backends/ceres.hpp"
#include "screwik/error.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::ceres_backend {
namespace {

struct CeresSettings {
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-20;
  double parameter_tolerance = 1e-14;
  double initial_trust_region_radius = 1e4;
};

double non_negative(const Settings& settings, const std::string& backend, const char* key,
                    double fallback) {
  const double value = settings.number(key, fallback);
  if (value < 0.0) {
    throw InputError("backend '" + backend + "': setting '" + key + "' must be >= 0, got " +
                     std::to_string(value));
  }
  return value;
}

CeresSettings read_settings(const std::string& backend,
                            const std::map<std::string, std::string>& given) {
  const Settings settings(backend, given);
  settings.allow_only({"function_tolerance", "gradient_tolerance", "parameter_tolerance",
                       "initial_trust_region_radius"});
  CeresSettings out;
  out.function_tolerance =
      non_negative(settings, backend, "function_tolerance", out.function_tolerance);
  out.gradient_tolerance =
      non_negative(settings, backend, "gradient_tolerance", out.gradient_tolerance);
  out.parameter_tolerance =
      non_negative(settings, backend, "parameter_tolerance", out.parameter_tolerance);
  out.initial_trust_region_radius =
      settings.number("initial_trust_region_radius", out.initial_trust_region_radius);
  if (!(out.initial_trust_region_radius > 0.0)) {
    throw InputError("backend '" + backend +
                     "': setting 'initial_trust_region_radius' must be > 0");
  }
  return out;
}

// Ends the Ceres solve as soon as the current iterate meets the eq-77 tolerances or the time
// budget is spent, and records the trace. Ceres has copied the iterate into the parameter block
// before it calls this (Solver::Options::update_state_every_iteration).
class StopOnPoseError final : public ceres::IterationCallback {
 public:
  void start(const Objective& objective, SolveMonitor& monitor, const PoseResidual& residual,
             Workspace& kinematics, const double* q) {
    objective_ = &objective;
    monitor_ = &monitor;
    residual_ = &residual;
    kinematics_ = &kinematics;
    q_ = q;
    converged_ = out_of_time_ = false;
  }

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    PoseError error;
    double f = 0.0;
    if (!residual_->last_evaluation(q_, error, f)) {
      const Eigen::Map<const Eigen::VectorXd> q(q_, kinematics_->dof());
      forward_kinematics(objective_->robot(), q, *kinematics_);
      error = objective_->pose_error(*kinematics_);
      f = objective_->value(*kinematics_);
    }
    monitor_->record(summary.iteration, f, error,
                     summary.iteration == 0 ? StepKind::kNone : StepKind::kOther);
    converged_ = monitor_->converged(error);
    out_of_time_ = !converged_ && monitor_->out_of_time();
    return converged_ || out_of_time_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                      : ceres::SOLVER_CONTINUE;
  }

  bool out_of_time() const { return out_of_time_; }

 private:
  const Objective* objective_ = nullptr;
  SolveMonitor* monitor_ = nullptr;
  const PoseResidual* residual_ = nullptr;
  Workspace* kinematics_ = nullptr;
  const double* q_ = nullptr;
  bool converged_ = false;
  bool out_of_time_ = false;
};

ceres::Problem::Options problem_options() {
  ceres::Problem::Options options;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

// The problem (one residual block over the joint vector q) is built once per robot; each solve
// only resets q, the bounds and the objective the residual evaluates.
class CeresWorkspace final : public BackendWorkspace {
 public:
  explicit CeresWorkspace(const Robot& robot)
      : kinematics(robot),
        q(Eigen::VectorXd::Zero(robot.dof())),
        residual(robot),
        problem(problem_options()) {
    problem.AddResidualBlock(&residual, nullptr, q.data());
    solver_options.linear_solver_type = ceres::DENSE_QR;
    solver_options.logging_type = ceres::SILENT;
    solver_options.minimizer_progress_to_stdout = false;
    solver_options.num_threads = 1;
    solver_options.update_state_every_iteration = true;
    solver_options.callbacks.push_back(&stop);
  }

  Workspace kinematics;
  Eigen::VectorXd q;  // the parameter block, optimised in place (its address never changes)
  PoseResidual residual;
  StopOnPoseError stop;
  ceres::Problem problem;
  ceres::Solver::Options solver_options;
  ceres::Solver::Summary summary;
};

class CeresBackend final : public Backend {
 public:
  CeresBackend(std::string name, std::string description, ceres::TrustRegionStrategyType strategy)
      : name_(std::move(name)), description_(std::move(description)), strategy_(strategy) {}

  std::string name() const override { return name_; }
  std::string description() const override { return description_; }

  void check_settings(const std::map<std::string, std::string>& settings) const override {
    read_settings(name_, settings);
  }

  std::unique_ptr<BackendWorkspace> make_workspace(const Robot& robot) const override {
    return std::make_unique<CeresWorkspace>(robot);
  }

  void solve(const Objective& given, const Eigen::VectorXd& seed, const SolveOptions& options,
             BackendWorkspace& workspace, SolveResult& result) const override;

 private:
  std::string name_, description_;
  ceres::TrustRegionStrategyType strategy_;
};

void set_bounds(const Robot& robot, ceres::Problem& problem, double* q) {
  constexpr double kNone = std::numeric_limits<double>::max();  // Ceres' "unbounded"
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    problem.SetParameterLowerBound(q, i, joint.has_limits ? joint.lower : -kNone);
    problem.SetParameterUpperBound(q, i, joint.has_limits ? joint.upper : kNone);
  }
}

void CeresBackend::solve(const Objective& given, const Eigen::VectorXd& seed,
                         const SolveOptions& options, BackendWorkspace& workspace,
                         SolveResult& result) const {
  result.backend = name_;
  const Objective objective = objective_with_options(given, options);
  SolveMonitor monitor(objective, options, result);
  if (!monitor.accept_seed_and_lambda(seed)) return;
  auto* ws = monitor.accept_workspace<CeresWorkspace>(
      workspace, name_, [&](const CeresWorkspace& own) { return own.q.size() == seed.size(); });
  if (ws == nullptr) return;
  CeresSettings settings;
  if (!monitor.accept_settings([&] { settings = read_settings(name_, options.settings); })) return;

  const Robot& robot = objective.robot();
  // Ceres requires a feasible start: clamp the seed into the limits (and wrap continuous joints).
  ws->q = seed;
  robot.normalize(ws->q);
  set_bounds(robot, ws->problem, ws->q.data());
  ws->residual.set_objective(objective);
  ws->stop.start(objective, monitor, ws->residual, ws->kinematics, ws->q.data());

  ceres::Solver::Options& o = ws->solver_options;
  o.trust_region_strategy_type = strategy_;
  o.max_num_iterations = options.max_iterations;
  o.max_solver_time_in_seconds =
      options.time_budget_ms
          ? std::max(0.0, *options.time_budget_ms * 1e-3 - monitor.elapsed_us() * 1e-6)
          : 1e9;
  o.function_tolerance = settings.function_tolerance;
  o.gradient_tolerance = settings.gradient_tolerance;
  o.parameter_tolerance = settings.parameter_tolerance;
  o.initial_trust_region_radius = settings.initial_trust_region_radius;
  ceres::Solve(o, &ws->problem, &ws->summary);

  const ceres::Solver::Summary& summary = ws->summary;
  const int iterations = summary.iterations.empty() ? 0 : summary.iterations.back().iteration;
  robot.normalize(ws->q);  // wraps continuous joints; the bounds kept the others in range
  const PoseError error = objective.pose_error(ws->q, ws->kinematics);
  SolveStatus status = SolveStatus::kLocalMinimum;
  std::string message;
  if (monitor.converged(error)) {
    status = SolveStatus::kConverged;
  } else if (ws->stop.out_of_time() || (summary.termination_type == ceres::NO_CONVERGENCE &&
                                        iterations < options.max_iterations)) {
    status = SolveStatus::kTimeLimit;
  } else if (summary.termination_type == ceres::NO_CONVERGENCE) {
    status = SolveStatus::kIterationLimit;
  } else {
    message = "Ceres stopped before the tolerances were met: " + summary.message;
  }
  monitor.finish(ws->q, iterations, status, ws->kinematics, message.c_str());
}

}  // namespace
}  // namespace screwik::ceres_backend

namespace screwik {

void register_ceres_backends(BackendRegistry& registry) {
  registry.add_named<ceres_backend::CeresBackend>(
      "ceres-lm", "Ceres Levenberg-Marquardt on the residual form, analytic Jacobian",
      ceres::LEVENBERG_MARQUARDT);
  registry.add_named<ceres_backend::CeresBackend>(
      "ceres-dogleg", "Ceres dogleg trust region on the residual form, analytic Jacobian",
      ceres::DOGLEG);
}

}  // namespace screwik
