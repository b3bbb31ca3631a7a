#include "levenberg_marquardt_backend.hpp"

#include <algorithm>
#include <cmath>

#include "native_workspace.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::native {

LevenbergMarquardtWorkspace::LevenbergMarquardtWorkspace(const Robot& robot)
    : BackendWorkspace(robot),
      q(robot.dof()),
      q_trial(robot.dof()),
      step(robot.dof()),
      gradient(robot.dof()),
      rhs(robot.dof()),
      damping(robot.dof()),
      jacobian(12, robot.dof()),
      normal(robot.dof(), robot.dof()),
      system(robot.dof(), robot.dof()),
      cholesky(robot.dof()) {}

LevenbergMarquardtBackend::LevenbergMarquardtBackend(const BackendInfo& info,
                                                     const BackendOptions& options)
    : Backend(info),
      parameters_(resolve_options<LevenbergMarquardtOptions>(
          info, options, "LevenbergMarquardtOptions",
          [](SettingsReader& s, LevenbergMarquardtOptions& o) {
            s.number("initial_damping", o.initial_damping);
            s.integer("stall_iterations", o.stall_iterations);
            s.number("stall_decrease", o.stall_decrease);
            s.number("max_damping", o.max_damping);
          })) {
  require_valid_options(name(), parameters_.problem());
}

void LevenbergMarquardtBackend::check_robot(const Robot& robot) const {
  check_native_dof(robot, name());
}

std::unique_ptr<BackendWorkspace> LevenbergMarquardtBackend::create_workspace(
    const Robot& robot) const {
  return std::make_unique<LevenbergMarquardtWorkspace>(robot);
}

namespace {

// r, J, JᵀJ and Jᵀr at the configuration whose forward kinematics ws.kinematics holds.
void linearise(const Objective& objective, LevenbergMarquardtWorkspace& ws) {
  objective.residual(ws.kinematics, ws.residual);
  objective.residual_jacobian(ws.kinematics, ws.jacobian);
  // Coefficient-wise products: at these sizes (12 × n, n small) Eigen's blocked GEMM costs more
  // in packing than in arithmetic.
  ws.normal.noalias() = ws.jacobian.transpose().lazyProduct(ws.jacobian);
  ws.gradient.noalias() = ws.jacobian.transpose().lazyProduct(ws.residual);
}

}  // namespace

RunEnd LevenbergMarquardtBackend::run(const Objective& objective, const Eigen::VectorXd& seed,
                                      const RunOptions& options, BackendWorkspace& workspace,
                                      SolveMonitor& monitor, Eigen::VectorXd& q) const {
  auto& ws = static_cast<LevenbergMarquardtWorkspace&>(workspace);
  const LevenbergMarquardtOptions& parameters = parameters_;
  const Robot& robot = objective.robot();
  const int n = robot.dof();
  const double inverse_length_sq = 1.0 / (robot.length_scale() * robot.length_scale());
  for (int i = 0; i < n; ++i) ws.damping[i] = robot.joint(i).is_prismatic() ? inverse_length_sq : 1;

  ws.q = seed;
  normalize(robot, ws.q);
  forward_kinematics(robot, ws.q, ws.kinematics);
  double f = objective.value(ws.kinematics);
  PoseError error = objective.pose_error(ws.kinematics);
  linearise(objective, ws);
  monitor.record(0, f, error, steps::kNone);

  // μ in units of the curvature at the seed, so that initial_damping and max_damping are
  // relative; a seed where no joint moves the tool (all of JᵀJ zero) starts at μ = 1.
  double curvature = 0.0;
  for (int i = 0; i < n; ++i) curvature = std::max(curvature, ws.normal(i, i) / ws.damping[i]);
  if (!(curvature > 0.0)) curvature = 1.0;
  double mu = parameters.initial_damping * curvature;
  const double max_mu = parameters.max_damping * curvature;
  // Both tolerances 0 means "run to the iteration limit": no early stop then.
  const bool may_stop_early = !monitor.runs_to_iteration_limit();
  double nu = 2.0;
  int stalled = 0;
  int iterations = 0;
  SolveStatus status =
      monitor.converged(error) ? SolveStatus::kConverged : SolveStatus::kIterationLimit;
  std::string_view message;
  while (status == SolveStatus::kIterationLimit && iterations < options.max_iterations) {
    if (monitor.stop_requested()) {
      status = SolveStatus::kStopped;
      break;
    }
    if (monitor.out_of_time()) {
      status = SolveStatus::kTimeLimit;
      break;
    }
    ws.system = ws.normal;
    ws.system.diagonal() += mu * ws.damping;
    ws.rhs = -ws.gradient;
    for (int i = 0; i < n; ++i) {
      // On a limit that the descent direction −Jᵀr pushes it through.
      if (!leaves_limits(robot.joint(i), ws.q[i], -ws.gradient[i])) continue;
      ws.system.row(i).setZero();
      ws.system.col(i).setZero();
      ws.system(i, i) = 1.0;
      ws.rhs[i] = 0.0;
    }
    ws.cholesky.compute(ws.system);
    ws.step = ws.cholesky.solve(ws.rhs);
    // The step actually taken: clamped at the limits (continuous joints wrap afterwards, which
    // does not change the pose).
    for (int i = 0; i < n; ++i) {
      const Joint& joint = robot.joint(i);
      if (joint.has_limits) {
        ws.step[i] = std::clamp(ws.q[i] + ws.step[i], joint.lower, joint.upper) - ws.q[i];
      }
    }
    // The decrease the model ‖r + Jδ‖² predicts.
    const double predicted =
        -(2.0 * ws.gradient.dot(ws.step) + ws.step.dot(ws.normal.lazyProduct(ws.step)));
    ws.q_trial = ws.q + ws.step;
    normalize(robot, ws.q_trial);
    forward_kinematics(robot, ws.q_trial, ws.kinematics);
    const double f_trial = objective.value(ws.kinematics);
    ++iterations;

    if (ws.cholesky.info() == Eigen::Success && predicted > 0.0 && f_trial < f) {
      const double rho = (f - f_trial) / predicted;
      mu *= std::max(1.0 / 3.0, 1.0 - (2.0 * rho - 1.0) * (2.0 * rho - 1.0) * (2.0 * rho - 1.0));
      // μ ≤ f (Sugihara's damping, IEEE T-RO 2011): as f → 0 the step becomes Gauss–Newton's,
      // whose convergence is quadratic on a zero-residual problem; Nielsen's rule alone shrinks μ
      // only threefold per step, which leaves a near-singular JᵀJ damped for several iterations.
      // The floor keeps JᵀJ + μD positive definite at f = 0.
      mu = std::max(std::min(mu, f_trial), 1e-15 * curvature);
      nu = 2.0;
      stalled = f - f_trial < parameters.stall_decrease * f ? stalled + 1 : 0;
      ws.q = ws.q_trial;
      f = f_trial;
      error = objective.pose_error(ws.kinematics);
      linearise(objective, ws);
      monitor.record(iterations, f, error, steps::kDampedGaussNewton);
      if (monitor.converged(error)) {
        status = SolveStatus::kConverged;
      } else if (may_stop_early && parameters.stall_iterations > 0 &&
                 stalled >= parameters.stall_iterations) {
        status = SolveStatus::kLocalMinimum;
        message = "no progress: f decreases too slowly (a local minimum or a flat valley)";
      }
    } else {
      mu = std::min(mu * nu, max_mu);
      nu = std::min(2.0 * nu, 1e6);
      monitor.record(iterations, f, error, steps::kRejected);
      if (may_stop_early && mu == max_mu) {
        status = SolveStatus::kLocalMinimum;
        message = "no progress: no step lowers f (a local minimum of f)";
      }
    }
  }
  q = ws.q;
  return {status, iterations, message};
}

}  // namespace screwik::native
