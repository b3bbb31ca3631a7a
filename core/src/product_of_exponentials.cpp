#include "screwik/product_of_exponentials.hpp"

namespace screwik {

void compose_rigid(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, Eigen::Matrix4d& out) {
  out.topLeftCorner<3, 3>().noalias() = a.topLeftCorner<3, 3>() * b.topLeftCorner<3, 3>();
  out.topRightCorner<3, 1>().noalias() =
      a.topLeftCorner<3, 3>() * b.topRightCorner<3, 1>() + a.topRightCorner<3, 1>();
  out.row(3) << 0.0, 0.0, 0.0, 1.0;
}

const Eigen::Matrix4d& forward_kinematics(const Robot& robot,
                                          const Eigen::Ref<const Eigen::VectorXd>& q,
                                          Workspace& ws) {
  const int n = robot.dof();
  for (int i = 0; i < n; ++i) {
    const Joint& joint = robot.joint(i);
    const std::size_t k = static_cast<std::size_t>(i);
    ws.joint_transforms[k] = exp_se3(joint.screw(), q[i]);
    const Eigen::Matrix4d& before = ws.prefix[k];
    // S'_i = Ad(prefix_i) S_i: ω' = Rω, v' = Rv + p × ω'.
    const Eigen::Matrix3d R = before.topLeftCorner<3, 3>();
    const Eigen::Vector3d p = before.topRightCorner<3, 1>();
    const Eigen::Vector3d w = R * joint.omega;
    ws.space_screws[k].head<3>() = w;
    ws.space_screws[k].tail<3>() = R * joint.v + p.cross(w);
    compose_rigid(before, ws.joint_transforms[k], ws.prefix[k + 1]);
  }
  compose_rigid(ws.prefix[static_cast<std::size_t>(n)], robot.home(), ws.pose);
  return ws.pose;
}

Eigen::Matrix4d forward_kinematics(const Robot& robot, const Eigen::VectorXd& q) {
  robot.check_configuration(q);
  Workspace ws(robot);
  return forward_kinematics(robot, q, ws);
}

void space_jacobian(const Workspace& ws, Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) {
  for (int i = 0; i < ws.dof(); ++i) J.col(i) = ws.space_screws[static_cast<std::size_t>(i)];
}

}  // namespace screwik
