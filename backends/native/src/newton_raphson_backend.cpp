#include "native_backends.hpp"
#include "newton_step.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::native {

// Modern Robotics' IKinSpace: V_s = Ad_T log(T⁻¹ T_d), Θ ← Θ + pinv(J_s(Θ)) V_s.
StepKind NewtonRaphsonBackend::iterate(const Objective& objective, const NiccdOptions&,
                                       NativeWorkspace& ws, IterationState&) const {
  const Robot& robot = objective.robot();
  Workspace& kin = ws.kinematics;
  const Eigen::Matrix4d& T = forward_kinematics(robot, ws.q, kin);
  const Vector6d twist = adjoint(T) * log_se3(inverse_se3(T) * objective.target());
  space_jacobian(kin, ws.jacobian);
  ws.svd.compute(ws.jacobian);
  const auto& sigma = ws.svd.singularValues();
  // numpy.linalg.pinv's cut-off, as in the Modern Robotics reference code.
  const double cutoff = 1e-15 * 6.0 * (sigma.size() > 0 ? sigma[0] : 0.0);
  Eigen::Matrix<double, 6, 1> projected = ws.svd.matrixU().transpose() * twist;
  for (Eigen::Index k = 0; k < sigma.size(); ++k) {
    projected[k] = sigma[k] > cutoff ? projected[k] / sigma[k] : 0.0;
  }
  ws.q.noalias() += ws.svd.matrixV() * projected.head(sigma.size());
  normalize(robot, ws.q);
  return steps::kJacobianPseudoinverse;
}

}  // namespace screwik::native
