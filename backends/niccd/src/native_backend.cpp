#include "native_backend.hpp"

#include "newton_step.hpp"
#include "screwik/error.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::niccd {

void NativeBackend::check_robot(const Robot& robot) const { check_native_dof(robot, name()); }

NativeParameters NativeBackend::parse(const std::map<std::string, std::string>& settings) const {
  const std::string backend = name();
  const Settings s(backend, settings);
  if (uses_iccd()) {
    s.allow_only(
        {"epsilon_ca", "max_inner", "epsilon_2", "stall_iterations", "newton", "rescale_factor"});
  } else {
    s.allow_only({"epsilon_2", "stall_iterations"});
  }
  NativeParameters p;
  p.iccd.epsilon_ca = s.number("epsilon_ca", p.iccd.epsilon_ca);
  p.iccd.max_inner_iterations = s.integer("max_inner", p.iccd.max_inner_iterations);
  p.epsilon_2 = s.number("epsilon_2", p.epsilon_2);
  p.stall_iterations = s.integer("stall_iterations", p.stall_iterations);
  p.rescale_factor = s.number("rescale_factor", p.rescale_factor);
  const std::string newton = s.text("newton", "safeguarded");
  if (newton == "pinv") {
    p.iccd.newton = NewtonMode::kPseudoinverse;
  } else if (newton != "safeguarded") {
    throw InputError("backend '" + backend +
                     "': setting 'newton' is 'safeguarded' or 'pinv', got '" + newton + "'");
  }
  if (p.iccd.epsilon_ca < 0 || p.iccd.max_inner_iterations < 1 || p.epsilon_2 < 0 ||
      p.stall_iterations < 0 || !(p.rescale_factor > 0)) {
    throw InputError("backend '" + backend +
                     "': epsilon_ca, epsilon_2 and stall_iterations must be >= 0, max_inner >= 1, "
                     "rescale_factor > 0");
  }
  return p;
}

void NativeBackend::check_settings(const std::map<std::string, std::string>& settings) const {
  parse(settings);
}

std::unique_ptr<BackendWorkspace> NativeBackend::make_workspace(const Robot& robot) const {
  check_robot(robot);
  return std::make_unique<NativeWorkspace>(robot);
}

void NativeBackend::solve(const Objective& given, const Eigen::VectorXd& seed,
                          const SolveOptions& options, BackendWorkspace& workspace,
                          SolveResult& result) const {
  const Objective objective = objective_with_options(given, options);
  SolveMonitor monitor(objective, options, result);
  result.backend = name();
  result.restart = 0;
  if (!monitor.accept_seed_and_lambda(seed)) return;
  auto* native = monitor.accept_workspace<NativeWorkspace>(
      workspace, name(),
      [&](const NativeWorkspace& own) { return own.kinematics.dof() == given.robot().dof(); });
  if (native == nullptr) return;
  NativeWorkspace& ws = *native;
  NativeParameters parameters;
  if (!monitor.accept_settings([&] { parameters = parse(options.settings); })) return;
  const Robot& robot = objective.robot();
  Workspace& kin = ws.kinematics;

  // A seed outside the limits is first projected into them.
  ws.q = seed;
  project_to_limits(robot, ws.q);
  double f = objective.value(ws.q, kin);
  PoseError error = objective.pose_error(kin);
  monitor.record(0, f, error, StepKind::kNone);
  ws.q_best = ws.q;
  double f_best = f;

  IterationState state;
  state.monitor = &monitor;
  const bool stall_detection =
      parameters.stall_iterations > 0 && (monitor.tol_rot() > 0.0 || monitor.tol_pos() > 0.0);
  int stalled = 0;
  int iterations = 0;
  SolveStatus status = SolveStatus::kIterationLimit;
  if (monitor.converged(error)) {
    status = SolveStatus::kConverged;
  } else {
    while (iterations < options.max_iterations) {
      if (monitor.out_of_time()) {
        status = SolveStatus::kTimeLimit;
        break;
      }
      const StepKind step = iterate(objective, parameters, ws, state);
      ++iterations;
      f = objective.value(ws.q, kin);
      error = objective.pose_error(kin);
      monitor.record(iterations, f, error, step);
      if (monitor.converged(error)) {
        ws.q_best = ws.q;
        status = SolveStatus::kConverged;
        break;
      }
      if (f < f_best * (1.0 - 1e-9)) {
        stalled = 0;
      } else if (stall_detection && ++stalled >= parameters.stall_iterations) {
        status = SolveStatus::kLocalMinimum;
      }
      if (f < f_best) {
        f_best = f;
        ws.q_best = ws.q;
      }
      if (status == SolveStatus::kLocalMinimum) break;
    }
  }
  // Continuous joints are reported in (−π, π].
  project_to_limits(robot, ws.q_best);
  result.q = ws.q_best;
  monitor.finish(result.q, iterations, status, kin,
                 status == SolveStatus::kLocalMinimum ? "no progress: a local minimum of f" : "");
}

}  // namespace screwik::niccd
