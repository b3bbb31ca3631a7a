#include "gauss_newton_backend.hpp"

#include <Eigen/QR>

#include "screwik/backend_support.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::extension {
namespace {

class GaussNewtonWorkspace final : public BackendWorkspace {
 public:
  explicit GaussNewtonWorkspace(const Robot& robot)
      : BackendWorkspace(robot),
        q(robot.dof()),
        trial(robot.dof()),
        step(robot.dof()),
        jacobian(12, robot.dof()),
        qr(12, robot.dof()) {}

  Eigen::VectorXd q, trial, step;
  Vector12d residual;
  ResidualJacobian jacobian;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> qr;
};

class GaussNewtonBackend final : public Backend {
 public:
  GaussNewtonBackend(const BackendInfo& info, const BackendOptions& options)
      : Backend(info),
        options_(resolve_options<GaussNewtonOptions>(
            info, options, "GaussNewtonOptions", [](SettingsReader& s, GaussNewtonOptions& o) {
              s.number("armijo", o.armijo);
              s.integer("max_backtracks", o.max_backtracks);
            })) {
    require_valid_options(name(), options_.problem());
  }

 protected:
  std::unique_ptr<BackendWorkspace> create_workspace(const Robot& robot) const override {
    return std::make_unique<GaussNewtonWorkspace>(robot);
  }

  RunEnd run(const Objective& objective, const Eigen::VectorXd& seed, const RunOptions& options,
             BackendWorkspace& workspace, SolveMonitor& monitor,
             Eigen::VectorXd& q) const override {
    auto& ws = static_cast<GaussNewtonWorkspace&>(workspace);
    const Robot& robot = objective.robot();
    ws.q = seed;
    normalize(robot, ws.q);
    forward_kinematics(robot, ws.q, ws.kinematics);
    double f = objective.value(ws.kinematics);
    PoseError error = objective.pose_error(ws.kinematics);
    monitor.record(0, f, error, steps::kNone);
    RunEnd end{SolveStatus::kIterationLimit, 0, ""};
    while (!monitor.converged(error)) {
      if (end.iterations >= options.max_iterations) break;
      if (monitor.stop_requested()) {
        end.status = SolveStatus::kStopped;
        break;
      }
      if (monitor.out_of_time()) {
        end.status = SolveStatus::kTimeLimit;
        break;
      }
      objective.residual(ws.kinematics, ws.residual);
      objective.residual_jacobian(ws.kinematics, ws.jacobian);
      // Joints on a limit that the step pushes outwards leave the system (a projected
      // Gauss–Newton step), so that the line search runs along a direction that stays feasible.
      bool held_more = true;
      while (held_more) {
        ws.qr.compute(ws.jacobian);
        ws.step = -ws.qr.solve(ws.residual);
        held_more = false;
        for (int i = 0; i < robot.dof(); ++i) {
          if (leaves_limits(robot.joint(i), ws.q[i], ws.step[i])) {
            ws.jacobian.col(i).setZero();
            ws.step[i] = 0.0;
            held_more = true;
          }
        }
      }
      objective.residual_jacobian(ws.kinematics, ws.jacobian);
      const double slope = 2.0 * ws.residual.dot(ws.jacobian * ws.step);  // ∇fᵀδ
      double alpha = 1.0;
      bool accepted = false;
      for (int k = 0; k <= options_.max_backtracks && !accepted; ++k, alpha *= 0.5) {
        ws.trial = ws.q + alpha * ws.step;
        normalize(robot, ws.trial);
        const double f_trial = objective.value(ws.trial, ws.kinematics);
        if (f_trial < f && f_trial <= f + options_.armijo * alpha * slope) {
          accepted = true;
          f = f_trial;
        }
      }
      ++end.iterations;
      if (!accepted) {
        forward_kinematics(robot, ws.q, ws.kinematics);
        if (!monitor.runs_to_iteration_limit()) {
          end.status = SolveStatus::kLocalMinimum;
          end.message = "no step along the Gauss-Newton direction lowers f";
          break;
        }
        monitor.record(end.iterations, f, error, kArmijoStep);
        continue;
      }
      ws.q = ws.trial;
      error = objective.pose_error(ws.kinematics);
      monitor.record(end.iterations, f, error, kArmijoStep);
    }
    if (monitor.converged(error)) end.status = SolveStatus::kConverged;
    q = ws.q;
    return end;
  }

 private:
  GaussNewtonOptions options_;
};

}  // namespace

void register_gauss_newton_backend(BackendRegistry& registry) {
  registry.add<GaussNewtonBackend>("gauss-newton-armijo",
                                   "Gauss-Newton with Armijo backtracking (a test of the "
                                   "extension interface)");
}

}  // namespace screwik::extension
