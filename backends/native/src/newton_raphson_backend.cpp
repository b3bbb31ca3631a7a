#include "native_backends.hpp"
#include "newton_step.hpp"
#include "screwik/lie_group.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::native {
namespace {

// The task error of a goal other than the pose and its Jacobian, rows (ω, Ṗ): the angular velocity
// that turns the tool onto the goal and the velocity of the tool point toward it, each row a goal
// does not constrain zero. An axis goal's angular rows are projected onto the plane normal to R a,
// so the spin about the axis stays free. A bounded or weighted goal's task is its residual's.
Vector6d goal_task(const Objective& objective, const Workspace& kin, SpaceJacobian& J) {
  const Goal& goal = objective.goal();
  if (goal.uses_log_error()) {
    // J dΘ = −ρ is the Gauss-Newton step on the bounded or weighted residual.
    Vector6d residual;
    objective.log_residual(kin, residual, J);
    return -residual;
  }
  const Eigen::Matrix3d R = kin.pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d p = kin.pose.topRightCorner<3, 1>();
  Eigen::Matrix3d angular = Eigen::Matrix3d::Zero();
  Vector6d error = Vector6d::Zero();
  if (goal.kind() == GoalKind::kOrientation) {
    angular.setIdentity();
    error.head<3>() = log_so3(goal.rotation() * R.transpose());
  } else if (goal.kind() == GoalKind::kAxis) {
    const Eigen::Vector3d u = R * goal.tool_axis();
    const Eigen::Vector3d d = goal.base_direction();
    const Eigen::Vector3d normal = u.cross(d);
    const double sine = normal.norm();
    const double angle = std::atan2(sine, u.dot(d));
    // Antiparallel axes: any normal to u turns it onto d.
    const Eigen::Vector3d turn = sine > 1e-12 ? Eigen::Vector3d(normal / sine) : u.unitOrthogonal();
    angular = Eigen::Matrix3d::Identity() - u * u.transpose();
    error.head<3>() = angle * turn;
  }
  const double position_rows = goal.constrains_position() ? 1.0 : 0.0;
  error.tail<3>() = position_rows * (goal.position() - p);
  for (int i = 0; i < kin.dof(); ++i) {
    const Vector6d& s = kin.space_screws[static_cast<std::size_t>(i)];
    J.block<3, 1>(0, i) = angular * s.head<3>();
    J.block<3, 1>(3, i) = position_rows * (s.head<3>().cross(p) + s.tail<3>());
  }
  return error;
}

}  // namespace

// Modern Robotics' IKinSpace: V_s = Ad_T log(T⁻¹ T_d), Θ ← Θ + pinv(J_s(Θ)) V_s. Another goal
// takes the same step on its own task error and Jacobian (goal_task).
StepKind NewtonRaphsonBackend::iterate(const Objective& objective, const NiccdOptions&,
                                       NativeWorkspace& ws, IterationState&) const {
  const Robot& robot = objective.robot();
  Workspace& kin = ws.kinematics;
  const Eigen::Matrix4d& T = forward_kinematics(robot, ws.q, kin);
  Vector6d twist;
  if (objective.goal().kind() == GoalKind::kPose) {
    twist = adjoint(T) * log_se3(inverse_se3(T) * objective.target());
    space_jacobian(kin, ws.jacobian);
  } else {
    twist = goal_task(objective, kin, ws.jacobian);
  }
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
