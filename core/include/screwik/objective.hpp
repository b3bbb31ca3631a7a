// The IK objective of paper eq. 22,
//     f(Θ) = RErr + λ·PErr = ‖R(Θ) − R_e‖_F² + λ‖P(Θ) − P_e‖²,
// with its analytic gradient and Hessian, the residual vector r = (vec(R − R_e), √λ(P − P_e))
// (f = ‖r‖²) and its Jacobian for least-squares backends.
//
// Beside it, the other goals of goal.hpp, each f = ‖r‖² over the same 12-row residual with the
// rows it does not constrain zero:
//   position:    f = ‖P − P_e‖²,                 r = (0₉, P − P_e)            (λ has no role);
//   orientation: f = ‖R − R_e‖_F²,               r = (vec(R − R_e), 0₃);
//   axis:        f = ‖R a − d‖² + λ‖P − P_e‖²,   r = (R a − d, 0₆, √λ(P − P_e)).
// Each is f = ‖R A − B‖_F² + w‖P − P_e‖² with constant A, B (pose: I, R_e; position: 0, 0;
// orientation: I, R_e; axis: [a 0 0], [d 0 0]) and w (λ, 1, 0, λ), so that one gradient and one
// Hessian, written with C = A Bᵀ, serve every goal.
//
// Bounded and weighted goals are measured by the log-map error e = log_pose_error (goal.hpp),
// position first, with bounds b_k and weights w_k (Goal::bounds, Goal::weights) and the scales
// s = (λ, λ, λ, 1, 1, 1), so that weights are unitless and (1, …, 1) weighs position against
// rotation as eq. 22 does:
//   f = Σ_k w_k s_k max(0, |e_k| − b_k)²,  r = (ρ_rx, ρ_ry, ρ_rz, 0₆, ρ_x, ρ_y, ρ_z),
//   ρ_k = √(w_k s_k) sign(e_k) max(0, |e_k| − b_k).
// f is continuously differentiable; its gradient and r's Jacobian are analytic (through SO(3)'s
// right Jacobian inverse). These goals have no Hessian here: the coordinate-descent backends,
// its only users, do not take them.
//
// An Objective is a robot plus a goal plus λ: cheap to build, immutable, shareable. Every
// evaluation writes only into the caller's Workspace and allocates nothing.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "screwik/goal.hpp"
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
  // Any goal (a pose goal is the objective above). Throws InputError when λ is not > 0.
  Objective(const Robot& robot, const Goal& goal, double lambda);
  Objective(const Robot& robot, const Goal& goal);
  // An Objective refers to its robot: it cannot be built from a temporary one.
  Objective(const Robot&& robot, const Eigen::Matrix4d& target, double lambda) = delete;
  Objective(const Robot&& robot, const Eigen::Matrix4d& target) = delete;
  Objective(const Robot&& robot, const Eigen::Isometry3d& target, double lambda) = delete;
  Objective(const Robot&& robot, const Eigen::Isometry3d& target) = delete;
  Objective(const Robot&& robot, const Goal& goal, double lambda) = delete;
  Objective(const Robot&& robot, const Goal& goal) = delete;

  const Robot& robot() const { return *robot_; }
  const Goal& goal() const { return goal_; }
  // The goal's pose (Goal::pose(): identity rotation or zero position where it has none).
  const Eigen::Matrix4d& target() const { return goal_.pose(); }
  double lambda() const { return lambda_; }
  // w above: the weight of ‖P − P_e‖² in f.
  double position_weight() const { return position_weight_; }
  // The same robot and goal with another λ (NICCD's λ-rescaling, Algorithm 2 lines 24–30).
  Objective with_lambda(double lambda) const { return Objective(*robot_, goal_, lambda, 0); }
  // A and B above, in the frame of the base.
  const Eigen::Matrix3d& rotation_selector() const { return rotation_selector_; }
  const Eigen::Matrix3d& rotation_target() const { return rotation_target_; }

  // --- Evaluated from a workspace on which forward_kinematics(robot, Θ, ws) has run. ---
  double value(const Workspace& ws) const;
  double rotation_error_sq(const Workspace& ws) const;  // RErr = ‖R A − B‖_F² (pose: eq. 22)
  double position_error_sq(const Workspace& ws) const;  // PErr = ‖P − P_e‖² (0 for orientation)
  PoseError pose_error(const Workspace& ws) const;      // the goal's measures (pose: eq. 77)
  // ∂f/∂θ_i for i in [first, first + g.size()).
  void gradient(const Workspace& ws, Eigen::Ref<Eigen::VectorXd> g, int first = 0) const;
  // ∂²f/∂θ_i∂θ_j for i, j in [first, first + H.rows()). Throws std::logic_error for a bounded or
  // weighted goal (above).
  void hessian(const Workspace& ws, Eigen::Ref<Eigen::MatrixXd> H, int first = 0) const;
  void residual(const Workspace& ws, Vector12d& r) const;
  void residual_jacobian(const Workspace& ws, Eigen::Ref<ResidualJacobian> J) const;
  // Of a bounded or weighted goal: the six rows of r that it fills, position first (ρ_x … ρ_rz),
  // and their Jacobian, 6 × dof: the least-squares form a Gauss-Newton step takes.
  void log_residual(const Workspace& ws, Vector6d& r,
                    Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) const;

  // --- Convenience forms that run forward kinematics first. ---
  double value(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws) const;
  double value_and_gradient(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws,
                            Eigen::Ref<Eigen::VectorXd> g) const;
  double value_gradient_hessian(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws,
                                Eigen::Ref<Eigen::VectorXd> g, Eigen::Ref<Eigen::MatrixXd> H) const;
  PoseError pose_error(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws) const;

 private:
  Objective(const Robot& robot, const Goal& goal, double lambda, int /*unchecked*/);

  const Robot* robot_;
  Goal goal_;
  double lambda_;
  double position_weight_;
  Eigen::Matrix3d rotation_selector_, rotation_target_;
  Eigen::Matrix3d rotation_coupling_;  // C = A Bᵀ
  Vector6d bounds_;                    // of a bounded or weighted goal (Goal::bounds)
  Vector6d sqrt_scaled_weights_;       // √(w_k s_k) of a bounded or weighted goal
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
