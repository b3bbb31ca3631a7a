#include "native_backend.hpp"

#include "screwik/error.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::native {
namespace {

void read_common(SettingsReader& s, double& epsilon_2, int& stall_iterations) {
  s.number("epsilon_2", epsilon_2);
  s.integer("stall_iterations", stall_iterations);
}

}  // namespace

NiccdOptions resolve_native_options(const BackendInfo& info, const BackendOptions& options) {
  const NativeOptions given = resolve_options<NativeOptions>(
      info, options, "NativeOptions",
      [](SettingsReader& s, NativeOptions& o) { read_common(s, o.epsilon_2, o.stall_iterations); });
  require_valid_options(info.name, given.problem());
  NiccdOptions all;
  all.epsilon_2 = given.epsilon_2;
  all.stall_iterations = given.stall_iterations;
  return all;
}

NiccdOptions resolve_niccd_options(const BackendInfo& info, const BackendOptions& options) {
  const NiccdOptions o = resolve_options<NiccdOptions>(
      info, options, "NiccdOptions", [](SettingsReader& s, NiccdOptions& o) {
        s.number("epsilon_ca", o.epsilon_ca);
        s.integer("max_inner", o.max_inner);
        s.choice("newton", o.newton,
                 {{"safeguarded", NewtonMode::kSafeguarded}, {"pinv", NewtonMode::kPseudoinverse}});
        s.number("rescale_factor", o.rescale_factor);
        read_common(s, o.epsilon_2, o.stall_iterations);
      });
  require_valid_options(info.name, o.problem());
  return o;
}

NativeBackend::NativeBackend(BackendInfo info, const NiccdOptions& parameters)
    : Backend(std::move(info)), parameters_(parameters) {}

void NativeBackend::check_robot(const Robot& robot) const { check_native_dof(robot, name()); }

std::string NativeBackend::goal_problem(GoalKind kind) const {
  if (takes_log_error_goals() || (kind != GoalKind::kBounded && kind != GoalKind::kWeighted)) {
    return {};
  }
  return "backend '" + name() + "' cannot solve the '" + to_string(kind) +
         "' goal: coordinate descent needs an objective sinusoidal in each joint, and the log-map "
         "error is not (use lm, nr, ceres-* or nlopt-*)";
}

std::unique_ptr<BackendWorkspace> NativeBackend::create_workspace(const Robot& robot) const {
  return std::make_unique<NativeWorkspace>(robot);
}

RunEnd NativeBackend::run(const Objective& objective, const Eigen::VectorXd& seed,
                          const RunOptions& options, BackendWorkspace& workspace,
                          SolveMonitor& monitor, Eigen::VectorXd& q) const {
  NativeWorkspace& ws = static_cast<NativeWorkspace&>(workspace);
  const Robot& robot = objective.robot();
  Workspace& kin = ws.kinematics;

  // A seed outside the limits is first projected into them.
  ws.q = seed;
  normalize(robot, ws.q);
  double f = objective.value(ws.q, kin);
  PoseError error = objective.pose_error(kin);
  monitor.record(0, f, error, steps::kNone);
  ws.q_best = ws.q;
  double f_best = f;

  IterationState state;
  state.monitor = &monitor;
  const bool stall_detection =
      parameters_.stall_iterations > 0 && !monitor.runs_to_iteration_limit();
  int stalled = 0;
  int iterations = 0;
  SolveStatus status = SolveStatus::kIterationLimit;
  if (monitor.converged(error)) {
    status = SolveStatus::kConverged;
  } else {
    while (iterations < options.max_iterations) {
      if (monitor.stop_requested()) {
        status = SolveStatus::kStopped;
        break;
      }
      if (monitor.out_of_time()) {
        status = SolveStatus::kTimeLimit;
        break;
      }
      const StepKind step = iterate(objective, parameters_, ws, state);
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
      } else if (stall_detection && ++stalled >= parameters_.stall_iterations) {
        status = SolveStatus::kLocalMinimum;
      }
      if (f < f_best) {
        f_best = f;
        ws.q_best = ws.q;
      }
      if (status == SolveStatus::kLocalMinimum) break;
    }
  }
  q = ws.q_best;
  return {status, iterations,
          status == SolveStatus::kLocalMinimum ? "no progress: a local minimum of f" : ""};
}

}  // namespace screwik::native
