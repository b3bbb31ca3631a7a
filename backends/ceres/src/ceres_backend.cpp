#include <ceres/iteration_callback.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <limits>
#include <memory>
#include <string>

#include "pose_residual.hpp"
#include "screwik/backend_support.hpp"
#include "screwik/backends/ceres.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/option_check.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::ceres_backend {
namespace {

// Ends the Ceres run as soon as the current iterate meets the eq-77 tolerances or the time
// budget is spent, aborts it once a stop is requested (RunOptions::stop), and records the trace.
// Ceres has copied the iterate into the parameter block before it calls this
// (Solver::Options::update_state_every_iteration).
class StopOnPoseError final : public ceres::IterationCallback {
 public:
  // The residual, the kinematics and the parameter block q of the workspace this belongs to.
  StopOnPoseError(const PoseResidual& residual, Workspace& kinematics, const double* q)
      : residual_(residual), kinematics_(kinematics), q_(q) {}

  // The objective and the monitor of the run about to start, used until unbind().
  void bind(const Objective& objective, SolveMonitor& monitor) {
    objective_ = &objective;
    monitor_ = &monitor;
    converged_ = out_of_time_ = false;
  }
  void unbind() {
    objective_ = nullptr;
    monitor_ = nullptr;
  }

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    PoseError error;
    double f = 0.0;
    if (!residual_.last_evaluation(q_, error, f)) {
      const Eigen::Map<const Eigen::VectorXd> q(q_, kinematics_.dof());
      forward_kinematics(objective_->robot(), q, kinematics_);
      error = objective_->pose_error(kinematics_);
      f = objective_->value(kinematics_);
    }
    monitor_->record(summary.iteration, f, error,
                     summary.iteration == 0 ? steps::kNone : steps::kOther);
    converged_ = monitor_->converged(error);
    if (!converged_ && monitor_->stop_requested()) return ceres::SOLVER_ABORT;
    out_of_time_ = !converged_ && monitor_->out_of_time();
    return converged_ || out_of_time_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                      : ceres::SOLVER_CONTINUE;
  }

  // Whether the last run was ended by the time budget (kept after unbind()).
  bool out_of_time() const { return out_of_time_; }

 private:
  const PoseResidual& residual_;
  Workspace& kinematics_;
  const double* q_;
  const Objective* objective_ = nullptr;
  SolveMonitor* monitor_ = nullptr;
  bool converged_ = false;
  bool out_of_time_ = false;
};

ceres::Problem::Options problem_options() {
  ceres::Problem::Options options;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

// The problem (one residual block over the joint vector q) is built once per robot; each run
// only resets q, the bounds and the objective the residual evaluates.
class CeresWorkspace final : public BackendWorkspace {
 public:
  explicit CeresWorkspace(const Robot& robot)
      : BackendWorkspace(robot),
        q(Eigen::VectorXd::Zero(robot.dof())),
        residual(robot),
        stop(residual, kinematics, q.data()),
        problem(problem_options()) {
    problem.AddResidualBlock(&residual, nullptr, q.data());
    solver_options.linear_solver_type = ceres::DENSE_QR;
    solver_options.logging_type = ceres::SILENT;
    solver_options.minimizer_progress_to_stdout = false;
    solver_options.num_threads = 1;
    solver_options.update_state_every_iteration = true;
    solver_options.callbacks.push_back(&stop);
  }

  Eigen::VectorXd q;  // the parameter block, optimised in place (its address never changes)
  PoseResidual residual;
  StopOnPoseError stop;
  ceres::Problem problem;
  ceres::Solver::Options solver_options;
  ceres::Solver::Summary summary;
  std::string message;  // the last run's RunEnd::message, when it needs Ceres' text
};

// Binds the run's objective and monitor into the workspace for the duration of one run, and
// unbinds them on every exit path (Ceres may throw), so that the workspace never keeps a pointer
// to a finished run's objects.
class RunBinding {
 public:
  RunBinding(CeresWorkspace& ws, const Objective& objective, SolveMonitor& monitor) : ws_(ws) {
    ws_.residual.bind(objective);
    ws_.stop.bind(objective, monitor);
  }
  ~RunBinding() {
    ws_.residual.unbind();
    ws_.stop.unbind();
  }
  RunBinding(const RunBinding&) = delete;
  RunBinding& operator=(const RunBinding&) = delete;

 private:
  CeresWorkspace& ws_;
};

void set_bounds(const Robot& robot, ceres::Problem& problem, double* q) {
  constexpr double kNone = std::numeric_limits<double>::max();  // Ceres' "unbounded"
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    problem.SetParameterLowerBound(q, i, joint.has_limits ? joint.lower : -kNone);
    problem.SetParameterUpperBound(q, i, joint.has_limits ? joint.upper : kNone);
  }
}

class CeresBackend final : public Backend {
 public:
  CeresBackend(const BackendInfo& info, const BackendOptions& options,
               ceres::TrustRegionStrategyType strategy)
      : Backend(info),
        parameters_(resolve_options<CeresOptions>(
            info, options, "CeresOptions",
            [](SettingsReader& s, CeresOptions& o) {
              s.number("function_tolerance", o.function_tolerance);
              s.number("gradient_tolerance", o.gradient_tolerance);
              s.number("parameter_tolerance", o.parameter_tolerance);
              s.number("initial_trust_region_radius", o.initial_trust_region_radius);
            })),
        strategy_(strategy) {
    require_valid_options(name(), parameters_.problem());
  }

 protected:
  std::unique_ptr<BackendWorkspace> create_workspace(const Robot& robot) const override {
    return std::make_unique<CeresWorkspace>(robot);
  }

  RunEnd run(const Objective& objective, const Eigen::VectorXd& seed, const RunOptions& options,
             BackendWorkspace& workspace, SolveMonitor& monitor, Eigen::VectorXd& q) const override;

 private:
  CeresOptions parameters_;
  ceres::TrustRegionStrategyType strategy_;
};

RunEnd CeresBackend::run(const Objective& objective, const Eigen::VectorXd& seed,
                         const RunOptions& options, BackendWorkspace& workspace,
                         SolveMonitor& monitor, Eigen::VectorXd& q) const {
  auto& ws = static_cast<CeresWorkspace&>(workspace);
  const Robot& robot = objective.robot();
  // Ceres requires a feasible start: clamp the seed into the limits (and wrap continuous joints).
  ws.q = seed;
  normalize(robot, ws.q);
  set_bounds(robot, ws.problem, ws.q.data());

  ceres::Solver::Options& o = ws.solver_options;
  o.trust_region_strategy_type = strategy_;
  o.max_num_iterations = options.max_iterations;
  o.max_solver_time_in_seconds = monitor.remaining_seconds().value_or(1e9);
  o.function_tolerance = parameters_.function_tolerance;
  o.gradient_tolerance = parameters_.gradient_tolerance;
  o.parameter_tolerance = parameters_.parameter_tolerance;
  o.initial_trust_region_radius = parameters_.initial_trust_region_radius;
  {
    const RunBinding binding(ws, objective, monitor);
    ceres::Solve(o, &ws.problem, &ws.summary);
  }

  const ceres::Solver::Summary& summary = ws.summary;
  const int iterations = summary.iterations.empty() ? 0 : summary.iterations.back().iteration;
  normalize(robot, ws.q);  // wraps continuous joints; the bounds kept the others in range
  q = ws.q;
  const PoseError error = objective.pose_error(ws.q, ws.kinematics);
  if (monitor.converged(error)) return {SolveStatus::kConverged, iterations, {}};
  if (monitor.stop_requested()) return {SolveStatus::kStopped, iterations, {}};
  if (ws.stop.out_of_time() ||
      (summary.termination_type == ceres::NO_CONVERGENCE && iterations < options.max_iterations)) {
    return {SolveStatus::kTimeLimit, iterations, {}};
  }
  if (summary.termination_type == ceres::NO_CONVERGENCE) {
    return {SolveStatus::kIterationLimit, iterations, {}};
  }
  ws.message = "Ceres stopped before the tolerances were met: " + summary.message;
  return {SolveStatus::kLocalMinimum, iterations, ws.message};
}

}  // namespace
}  // namespace screwik::ceres_backend

namespace screwik {

std::string CeresOptions::problem() const {
  return OptionCheck()
      .require(is_finite_non_negative(function_tolerance), "function_tolerance",
               "a finite number >= 0", function_tolerance)
      .require(is_finite_non_negative(gradient_tolerance), "gradient_tolerance",
               "a finite number >= 0", gradient_tolerance)
      .require(is_finite_non_negative(parameter_tolerance), "parameter_tolerance",
               "a finite number >= 0", parameter_tolerance)
      .require(is_finite_positive(initial_trust_region_radius), "initial_trust_region_radius",
               "a finite number > 0", initial_trust_region_radius)
      .problem();
}

void register_ceres_backends(BackendRegistry& registry) {
  registry.add<ceres_backend::CeresBackend>(
      "ceres-lm", "Ceres Levenberg-Marquardt on the residual form, analytic Jacobian",
      ceres::LEVENBERG_MARQUARDT);
  registry.add<ceres_backend::CeresBackend>(
      "ceres-dogleg", "Ceres dogleg trust region on the residual form, analytic Jacobian",
      ceres::DOGLEG);
}

}  // namespace screwik
