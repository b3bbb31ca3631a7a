// The IK objective of paper eq. 22,
//     f(Θ) = RErr + λ·PErr = ‖R(Θ) − R_e‖_F² + λ‖P(Θ) − P_e‖²,
// with its analytic gradient and Hessian, the residual vector r = (vec(R − R_e), √λ(P − P_e))
// (f = ‖r‖²) and its Jacobian for least-squares backends.
//
// An Objective is a robot plus a target pose plus λ: cheap to build, immutable, shareable. Every
// evaluation writes only into the caller's Workspace and allocates nothing.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "screwik/pose_error.hpp"
#include "screwik/robot.hpp"
#include "screwik/workspace.hpp"

namespace screwik {

using Vector12d = Eigen::Matrix<double, 12, 1>;
using ResidualJacobian = Eigen::Matrix<double, 12, Eigen::Dynamic>;

class Objective {
 public:
  // Throws InputError when the target is not finite or its rotation is not in SO(3)
  // (‖RᵀR − I‖ > 1e-6 or det R ≤ 0: project it first, see project_to_so3), or λ is not > 0.
  Objective(const Robot& robot, const Eigen::Matrix4d& target, double lambda);
  // λ = robot.default_lambda() (eq. 75).
  Objective(const Robot& robot, const Eigen::Matrix4d& target);
  // The same with the target as an isometry (target.matrix(), checked alike), as planners hold
  // poses.
  Objective(const Robot& robot, const Eigen::Isometry3d& target, double lambda);
  Objective(const Robot& robot, const Eigen::Isometry3d& target);
  // An Objective refers to its robot: it cannot be built from a temporary one.
  Objective(const Robot&& robot, const Eigen::Matrix4d& target, double lambda) = delete;
  Objective(const Robot&& robot, const Eigen::Matrix4d& target) = delete;
  Objective(const Robot&& robot, const Eigen::Isometry3d& target, double lambda) = delete;
  Objective(const Robot&& robot, const Eigen::Isometry3d& target) = delete;

  const Robot& robot() const { return *robot_; }
  const Eigen::Matrix4d& target() const { return target_; }
  double lambda() const { return lambda_; }
  // The same robot and target with another λ (NICCD's λ-rescaling, Algorithm 2 lines 24–30).
  Objective with_lambda(double lambda) const { return Objective(*robot_, target_, lambda, 0); }

  // --- Evaluated from a workspace on which forward_kinematics(robot, Θ, ws) has run. ---
  double value(const Workspace& ws) const;
  double rotation_error_sq(const Workspace& ws) const;  // RErr
  double position_error_sq(const Workspace& ws) const;  // PErr
  PoseError pose_error(const Workspace& ws) const;      // eq. 77
  // ∂f/∂θ_i for i in [first, first + g.size()).
  void gradient(const Workspace& ws, Eigen::Ref<Eigen::VectorXd> g, int first = 0) const;
  // ∂²f/∂θ_i∂θ_j for i, j in [first, first + H.rows()).
  void hessian(const Workspace& ws, Eigen::Ref<Eigen::MatrixXd> H, int first = 0) const;
  void residual(const Workspace& ws, Vector12d& r) const;
  void residual_jacobian(const Workspace& ws, Eigen::Ref<ResidualJacobian> J) const;

  // --- Convenience forms that run forward kinematics first. ---
  double value(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws) const;
  double value_and_gradient(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws,
                            Eigen::Ref<Eigen::VectorXd> g) const;
  double value_gradient_hessian(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws,
                                Eigen::Ref<Eigen::VectorXd> g, Eigen::Ref<Eigen::MatrixXd> H) const;
  PoseError pose_error(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws) const;

 private:
  Objective(const Robot& robot, const Eigen::Matrix4d& target, double lambda, int /*unchecked*/);

  const Robot* robot_;
  Eigen::Matrix4d target_;
  double lambda_;
};

// λ of paper eq. 75, λ = max RErr / max PErr = 8 / max PErr, with max PErr the squared diameter
// of the robot's reachable tool positions, estimated as the largest squared distance between two
// of 512 tool positions, by forward_kinematics at configurations drawn deterministically within
// the limits (ConfigurationSampler: continuous joints in (−π, π], prismatic joints without limits
// in ±L). Unit-invariant: scaling the lengths by k scales λ by 1/k². A tool that no joint moves
// gets 8 / L². Robot caches it as Robot::default_lambda().
double estimate_lambda(const Robot& robot);

// Throws InputError unless the pose is finite, has last row [0 0 0 1] and a rotation within
// `tolerance` of SO(3) (‖RᵀR − I‖_F) with det R > 0.
void check_target_pose(const Eigen::Matrix4d& pose, double tolerance = 1e-6);

}  // namespace screwik
