#include "screwik/objective.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "screwik/configuration_sampler.hpp"
#include "screwik/error.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik {
namespace {

const Vector6d& screw_of(const Workspace& ws, int i) {
  return ws.space_screws[static_cast<std::size_t>(i)];
}

// dP/dθ_i = ω'_i × P + v'_i: the velocity of the tool point under the space screw S'_i.
Eigen::Vector3d point_velocity(const Vector6d& s, const Eigen::Vector3d& p) {
  return s.head<3>().cross(p) + s.tail<3>();
}

// A bounded or weighted goal's error e = log_pose_error at a pose (position first), its residual
// ρ and the slope ∂ρ_k/∂e_k: √(w_k s_k) outside the bound, 0 inside it.
struct LogResidual {
  Vector6d error, residual, slope;
};

LogResidual log_residual_of(const Goal& goal, const Vector6d& bounds,
                            const Vector6d& sqrt_scaled_weights, const Eigen::Matrix4d& pose) {
  LogResidual t;
  t.error = log_pose_error(pose, goal.pose(), goal.error_frame());
  for (int k = 0; k < 6; ++k) {
    // A bound of 0 has no kink (ρ_k = √(w_k s_k) e_k): its slope holds at e_k = 0 too.
    const double e = t.error[k];
    const double outside = std::abs(e) - bounds[k];
    const bool active = outside > 0.0 || bounds[k] == 0.0;
    t.slope[k] = active ? sqrt_scaled_weights[k] : 0.0;
    t.residual[k] = active ? std::copysign(t.slope[k] * outside, e) : 0.0;
  }
  return t;
}

// The maps from the space twist of a joint to the derivative of e: ∂e_pos/∂θ_i = position Ṗ_i,
// ∂e_rot/∂θ_i = rotation ω'_i, with
//   tool frame: position = R_eᵀ, rotation = J_r⁻¹(φ) Rᵀ (d(R_eᵀR) = R_eᵀR [Rᵀω']dθ);
//   base frame: position = I,    rotation = J_l⁻¹(ψ)    (d(R R_eᵀ) = [ω'] R R_eᵀ dθ).
struct LogErrorMaps {
  Eigen::Matrix3d position, rotation;
};

LogErrorMaps log_error_maps(const Goal& goal, const Vector6d& error, const Eigen::Matrix4d& pose) {
  LogErrorMaps m;
  if (goal.error_frame() == ErrorFrame::kTool) {
    m.position = goal.rotation().transpose();
    m.rotation =
        so3_right_jacobian_inverse(error.tail<3>()) * pose.topLeftCorner<3, 3>().transpose();
  } else {
    m.position.setIdentity();
    m.rotation = so3_right_jacobian_inverse(error.tail<3>()).transpose();
  }
  return m;
}

// ∂ρ/∂θ_i of the joint with space screw s, the tool point at p (position first).
Vector6d log_residual_column(const LogResidual& t, const LogErrorMaps& m, const Vector6d& s,
                             const Eigen::Vector3d& p) {
  Vector6d column;
  column.head<3>() = t.slope.head<3>().cwiseProduct(m.position * point_velocity(s, p));
  column.tail<3>() = t.slope.tail<3>().cwiseProduct(m.rotation * s.head<3>());
  return column;
}

}  // namespace

void check_target_pose(const Eigen::Matrix4d& pose, double tolerance) {
  if (!pose.allFinite()) throw InputError("target pose contains NaN or infinity");
  if (pose.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw InputError("target pose must have last row [0, 0, 0, 1]");
  }
  const Eigen::Matrix3d R = pose.topLeftCorner<3, 3>();
  const double ortho = orthonormality_error(R);
  if (ortho > tolerance || R.determinant() <= 0.0) {
    std::ostringstream out;
    out << "target rotation is not in SO(3): ||R^T R - I|| = " << ortho
        << ", det R = " << R.determinant() << " (allowed: <= " << tolerance
        << " and det R > 0; project it onto SO(3) first)";
    throw InputError(out.str());
  }
}

Objective::Objective(const Robot& robot, const Goal& goal, double lambda)
    : Objective(robot, goal, lambda, 0) {
  if (!(lambda > 0.0) || !std::isfinite(lambda)) {
    std::ostringstream out;
    out << "lambda must be a finite number > 0, got " << lambda;
    throw InputError(out.str());
  }
}

Objective::Objective(const Robot& robot, const Goal& goal)
    : Objective(robot, goal, robot.default_lambda()) {}

Objective::Objective(const Robot& robot, const Eigen::Matrix4d& target, double lambda)
    : Objective(robot, Goal::pose(target), lambda) {}

Objective::Objective(const Robot& robot, const Eigen::Matrix4d& target)
    : Objective(robot, target, robot.default_lambda()) {}

Objective::Objective(const Robot& robot, const Eigen::Isometry3d& target, double lambda)
    : Objective(robot, target.matrix(), lambda) {}

Objective::Objective(const Robot& robot, const Eigen::Isometry3d& target)
    : Objective(robot, target.matrix()) {}

Objective::Objective(const Robot& robot, const Goal& goal, double lambda, int)
    : robot_(&robot), goal_(goal), lambda_(lambda) {
  switch (goal.kind()) {
    case GoalKind::kPose:
    case GoalKind::kOrientation:
      rotation_selector_.setIdentity();
      rotation_target_ = goal.rotation();
      break;
    case GoalKind::kPosition:
      rotation_selector_.setZero();
      rotation_target_.setZero();
      break;
    case GoalKind::kAxis:
      rotation_selector_.setZero();
      rotation_selector_.col(0) = goal.tool_axis();
      rotation_target_.setZero();
      rotation_target_.col(0) = goal.base_direction();
      break;
    case GoalKind::kBounded:
    case GoalKind::kWeighted:
      rotation_selector_.setZero();
      rotation_target_.setZero();
      break;
  }
  rotation_coupling_ = rotation_selector_ * rotation_target_.transpose();
  position_weight_ = goal.kind() == GoalKind::kPosition      ? 1.0
                     : goal.kind() == GoalKind::kOrientation ? 0.0
                                                             : lambda;
  Vector6d scales;
  scales << lambda, lambda, lambda, 1.0, 1.0, 1.0;
  bounds_ = goal.bounds();
  sqrt_scaled_weights_ = goal.weights().cwiseProduct(scales).cwiseSqrt();
}

double Objective::rotation_error_sq(const Workspace& ws) const {
  switch (goal_.kind()) {
    case GoalKind::kPose:
    case GoalKind::kOrientation:
      return (ws.pose.topLeftCorner<3, 3>() - goal_.pose().topLeftCorner<3, 3>()).squaredNorm();
    case GoalKind::kPosition:
      return 0.0;
    case GoalKind::kAxis:
      return (ws.pose.topLeftCorner<3, 3>() * goal_.tool_axis() - goal_.base_direction())
          .squaredNorm();
    case GoalKind::kBounded:
    case GoalKind::kWeighted:
      return log_residual_of(goal_, bounds_, sqrt_scaled_weights_, ws.pose)
          .residual.tail<3>()
          .squaredNorm();
  }
  return 0.0;
}

double Objective::position_error_sq(const Workspace& ws) const {
  if (goal_.kind() == GoalKind::kOrientation) return 0.0;
  if (goal_.uses_log_error()) {
    // Σ w_k max(0, |e_k| − b_k)² over x, y, z: ρ_k² without the scale λ.
    return log_residual_of(goal_, bounds_, sqrt_scaled_weights_, ws.pose)
               .residual.head<3>()
               .squaredNorm() /
           lambda_;
  }
  return (ws.pose.topRightCorner<3, 1>() - goal_.pose().topRightCorner<3, 1>()).squaredNorm();
}

double Objective::value(const Workspace& ws) const {
  if (goal_.uses_log_error()) {
    return log_residual_of(goal_, bounds_, sqrt_scaled_weights_, ws.pose).residual.squaredNorm();
  }
  return rotation_error_sq(ws) + position_weight_ * position_error_sq(ws);
}

PoseError Objective::pose_error(const Workspace& ws) const { return goal_.error(ws.pose); }

// With G = R C = R A Bᵀ and a = ω'_i: ∂‖RA − B‖²/∂θ_i = −2 tr(Bᵀ[a]RA) = −2 tr([a]G) =
// 4 a·vee(G) (pose: G = R R_eᵀ). This form stays accurate near the solution, where the trace form
// of eqs. 34–35 cancels to rounding noise.
// For a bounded or weighted goal ∂f/∂θ_i = 2 Σ_k ρ_k ∂ρ_k/∂θ_i = 2(a_rot·ω'_i + a_pos·Ṗ_i), with
// a_rot = rotationᵀ(slope ∘ ρ)_rot and a_pos = positionᵀ(slope ∘ ρ)_pos (LogErrorMaps).
void Objective::gradient(const Workspace& ws, Eigen::Ref<Eigen::VectorXd> g, int first) const {
  if (goal_.uses_log_error()) {
    const LogResidual t = log_residual_of(goal_, bounds_, sqrt_scaled_weights_, ws.pose);
    const LogErrorMaps m = log_error_maps(goal_, t.error, ws.pose);
    const Vector6d sloped = t.slope.cwiseProduct(t.residual);
    const Eigen::Vector3d a_pos = m.position.transpose() * sloped.head<3>();
    const Eigen::Vector3d a_rot = m.rotation.transpose() * sloped.tail<3>();
    const Eigen::Vector3d p = ws.pose.topRightCorner<3, 1>();
    for (Eigen::Index k = 0; k < g.size(); ++k) {
      const Vector6d& s = screw_of(ws, first + static_cast<int>(k));
      g[k] = 2.0 * (a_rot.dot(s.head<3>()) + a_pos.dot(point_velocity(s, p)));
    }
    return;
  }
  const Eigen::Matrix3d G = ws.pose.topLeftCorner<3, 3>() * rotation_coupling_;
  const Eigen::Vector3d skew_G = vee(G);
  const Eigen::Vector3d p = ws.pose.topRightCorner<3, 1>();
  const Eigen::Vector3d e = p - goal_.pose().topRightCorner<3, 1>();
  for (Eigen::Index k = 0; k < g.size(); ++k) {
    const Vector6d& s = screw_of(ws, first + static_cast<int>(k));
    g[k] = 4.0 * s.head<3>().dot(skew_G) + 2.0 * position_weight_ * e.dot(point_velocity(s, p));
  }
}

// For i ≤ j, ∂²T/∂θ_i∂θ_j = [S'_i][S'_j]T (S' the space screws at Θ). With a = ω'_i, b = ω'_j and
// G = R A Bᵀ as in the gradient:
//   ∂²‖RA − B‖² = −2 tr([a][b]G) = 2(a·b) tr G − 2 aᵀGb,
//   ∂²PErr = 2(Ṗ_i·Ṗ_j + e·(a × Ṗ_j)),  Ṗ_k = ω'_k × P + v'_k,  e = P − P_e.
// For the pose these are eqs. 41, 42 and 47, 48 written with the space screws instead of the
// per-joint frames.
void Objective::hessian(const Workspace& ws, Eigen::Ref<Eigen::MatrixXd> H, int first) const {
  if (goal_.uses_log_error()) {
    throw std::logic_error(std::string("Objective::hessian: the '") + to_string(goal_.kind()) +
                           "' goal has no Hessian (coordinate descent does not take it)");
  }
  const Eigen::Matrix3d G = ws.pose.topLeftCorner<3, 3>() * rotation_coupling_;
  const double trace_G = G.trace();
  const Eigen::Vector3d p = ws.pose.topRightCorner<3, 1>();
  const Eigen::Vector3d e = p - goal_.pose().topRightCorner<3, 1>();
  const Eigen::Index m = H.rows();
  for (Eigen::Index j = 0; j < m; ++j) {
    const Vector6d& sj = screw_of(ws, first + static_cast<int>(j));
    const Eigen::Vector3d b = sj.head<3>();
    const Eigen::Vector3d pj = point_velocity(sj, p);
    const Eigen::Vector3d Gb = G * b;
    for (Eigen::Index i = 0; i <= j; ++i) {
      const Vector6d& si = screw_of(ws, first + static_cast<int>(i));
      const Eigen::Vector3d a = si.head<3>();
      const Eigen::Vector3d pi = point_velocity(si, p);
      const double h = 2.0 * a.dot(b) * trace_G - 2.0 * a.dot(Gb) +
                       2.0 * position_weight_ * (pi.dot(pj) + e.dot(a.cross(pj)));
      H(i, j) = h;
      H(j, i) = h;
    }
  }
}

void Objective::residual(const Workspace& ws, Vector12d& r) const {
  const Eigen::Matrix3d R = ws.pose.topLeftCorner<3, 3>();
  if (goal_.uses_log_error()) {
    const LogResidual t = log_residual_of(goal_, bounds_, sqrt_scaled_weights_, ws.pose);
    r.head<3>() = t.residual.tail<3>();
    r.segment<6>(3).setZero();
    r.tail<3>() = t.residual.head<3>();
    return;
  }
  switch (goal_.kind()) {
    case GoalKind::kPose:
    case GoalKind::kOrientation: {
      const Eigen::Matrix3d D = R - goal_.pose().topLeftCorner<3, 3>();
      r.head<9>() = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(D.data());
      break;
    }
    case GoalKind::kPosition:
      r.head<9>().setZero();
      break;
    case GoalKind::kAxis:
      r.head<3>() = R * goal_.tool_axis() - goal_.base_direction();
      r.segment<6>(3).setZero();
      break;
    case GoalKind::kBounded:
    case GoalKind::kWeighted:
      break;
  }
  r.tail<3>() = std::sqrt(position_weight_) *
                (ws.pose.topRightCorner<3, 1>() - goal_.pose().topRightCorner<3, 1>());
}

void Objective::residual_jacobian(const Workspace& ws, Eigen::Ref<ResidualJacobian> J) const {
  const Eigen::Matrix3d R = ws.pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d p = ws.pose.topRightCorner<3, 1>();
  const Eigen::Vector3d tool_axis = R * goal_.tool_axis();
  if (goal_.uses_log_error()) {
    const LogResidual t = log_residual_of(goal_, bounds_, sqrt_scaled_weights_, ws.pose);
    const LogErrorMaps m = log_error_maps(goal_, t.error, ws.pose);
    for (int i = 0; i < ws.dof(); ++i) {
      const Vector6d column = log_residual_column(t, m, screw_of(ws, i), p);
      J.block<3, 1>(0, i) = column.tail<3>();
      J.block<6, 1>(3, i).setZero();
      J.block<3, 1>(9, i) = column.head<3>();
    }
    return;
  }
  const double sqrt_weight = std::sqrt(position_weight_);
  const GoalKind kind = goal_.kind();
  for (int i = 0; i < ws.dof(); ++i) {
    const Vector6d& s = screw_of(ws, i);
    const Eigen::Vector3d w = s.head<3>();
    if (kind == GoalKind::kPose || kind == GoalKind::kOrientation) {
      for (int c = 0; c < 3; ++c) J.block<3, 1>(3 * c, i) = w.cross(R.col(c));  // vec([ω']R)
    } else if (kind == GoalKind::kAxis) {
      J.block<3, 1>(0, i) = w.cross(tool_axis);
      J.block<6, 1>(3, i).setZero();
    } else {
      J.block<9, 1>(0, i).setZero();
    }
    J.block<3, 1>(9, i) = sqrt_weight * point_velocity(s, p);
  }
}

void Objective::log_residual(const Workspace& ws, Vector6d& r,
                             Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) const {
  const LogResidual t = log_residual_of(goal_, bounds_, sqrt_scaled_weights_, ws.pose);
  const LogErrorMaps m = log_error_maps(goal_, t.error, ws.pose);
  const Eigen::Vector3d p = ws.pose.topRightCorner<3, 1>();
  r = t.residual;
  for (int i = 0; i < ws.dof(); ++i) J.col(i) = log_residual_column(t, m, screw_of(ws, i), p);
}

double Objective::value(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws) const {
  forward_kinematics(*robot_, q, ws);
  return value(ws);
}

double Objective::value_and_gradient(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws,
                                     Eigen::Ref<Eigen::VectorXd> g) const {
  forward_kinematics(*robot_, q, ws);
  gradient(ws, g);
  return value(ws);
}

double Objective::value_gradient_hessian(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws,
                                         Eigen::Ref<Eigen::VectorXd> g,
                                         Eigen::Ref<Eigen::MatrixXd> H) const {
  forward_kinematics(*robot_, q, ws);
  gradient(ws, g);
  hessian(ws, H);
  return value(ws);
}

PoseError Objective::pose_error(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws) const {
  forward_kinematics(*robot_, q, ws);
  return pose_error(ws);
}

double estimate_lambda(const Robot& robot) {
  constexpr int kSamples = 512;
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(kSamples);
  ConfigurationSampler sampler(0x5C4E3D1Cull);
  Workspace ws(robot);
  Eigen::VectorXd q(robot.dof());
  for (int s = 0; s < kSamples; ++s) {
    sampler.sample(robot, q);
    positions.push_back(forward_kinematics(robot, q, ws).topRightCorner<3, 1>());
  }
  double diameter_sq = 0.0;
  for (int a = 0; a < kSamples; ++a) {
    for (int b = a + 1; b < kSamples; ++b) {
      diameter_sq = std::max(diameter_sq, (positions[a] - positions[b]).squaredNorm());
    }
  }
  // A tool that cannot move (no joint displaces it) has no position scale of its own: use L.
  const double L = robot.length_scale();
  if (diameter_sq <= 1e-18 * L * L) diameter_sq = L * L;
  return 8.0 / diameter_sq;
}

}  // namespace screwik
