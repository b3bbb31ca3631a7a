#include "joint_decomposition.hpp"

#include "screwik/lie_group.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::native {

void compute_suffixes(const Robot& robot, const Workspace& ws,
                      std::vector<Eigen::Matrix4d>& suffix) {
  const int n = robot.dof();
  if (n == 0) return;
  suffix[static_cast<std::size_t>(n - 1)] = robot.home();
  for (int i = n - 2; i >= 0; --i) {
    const std::size_t k = static_cast<std::size_t>(i);
    compose_rigid(ws.joint_transforms[k + 1], suffix[k + 1], suffix[k]);
  }
}

JointFrame joint_frame(const Objective& objective, const Eigen::Matrix4d& prefix,
                       const Eigen::Matrix4d& suffix) {
  // Eqs. 29–32: (R_t, P_t) is the target seen from the joint's own frame, prefix⁻¹ E. Another goal
  // puts its A and B (objective.hpp) in place of the rotations: R_a A and prefix⁻¹ B.
  const Eigen::Matrix4d& target = objective.target();
  const Eigen::Matrix3d Rp_t = prefix.topLeftCorner<3, 3>().transpose();
  JointFrame frame;
  const GoalKind kind = objective.goal().kind();
  if (kind == GoalKind::kPose || kind == GoalKind::kOrientation) {
    frame.R_a = suffix.topLeftCorner<3, 3>();
    frame.R_t.noalias() = Rp_t * target.topLeftCorner<3, 3>();
  } else {
    frame.R_a.noalias() = suffix.topLeftCorner<3, 3>() * objective.rotation_selector();
    frame.R_t.noalias() = Rp_t * objective.rotation_target();
  }
  frame.P_a = suffix.topRightCorner<3, 1>();
  frame.P_t.noalias() = Rp_t * (target.topRightCorner<3, 1>() - prefix.topRightCorner<3, 1>());
  return frame;
}

JointCoefficients joint_coefficients(const Objective& objective, int joint, const JointFrame& f) {
  const Joint& j = objective.robot().joint(joint);
  const double l2 = 2.0 * objective.position_weight();
  JointCoefficients c;
  if (j.is_prismatic()) {
    // Eqs. 36–37 with Ω = 0, and λ restored on θ.
    c.r3 = l2 * j.v.squaredNorm();
    c.r4 = l2 * (f.P_a - f.P_t).dot(j.v);
    return c;
  }
  const Eigen::Matrix3d W = hat(j.omega);
  const Eigen::Matrix3d W2 = W * W;
  const Eigen::Vector3d Wv = W * j.v;
  const Eigen::Vector3d W2v = W * Wv;
  // Eq. 34 and eq. 35; r3 = r4 = 0 because (I + Ω²)v = ω(ω·v) = 0 for a zero-pitch joint.
  c.r1 = l2 * ((f.P_t - f.P_a).dot(W2v) - f.P_t.dot(W * f.P_a)) -
         2.0 * f.R_t.cwiseProduct(W * f.R_a).sum();
  c.r2 = l2 * ((f.P_a + f.P_t).dot(Wv) - Wv.squaredNorm() + f.P_t.dot(W2 * f.P_a)) +
         2.0 * f.R_t.cwiseProduct(W2 * f.R_a).sum();
  return c;
}

double joint_value(const Objective& objective, int joint, const JointFrame& f, double theta) {
  const Eigen::Matrix4d E = exp_se3(objective.robot().joint(joint).screw(), theta);
  const Eigen::Matrix3d R = E.topLeftCorner<3, 3>();
  return (R * f.R_a - f.R_t).squaredNorm() +
         objective.position_weight() * (R * f.P_a + E.topRightCorner<3, 1>() - f.P_t).squaredNorm();
}

}  // namespace screwik::native
