#include "screwik/product_of_exponentials.hpp"

#include <string>

#include "screwik/error.hpp"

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

namespace {

void check_link(const Robot& robot, int link) {
  if (link < 0 || link >= robot.link_count()) {
    throw InputError("link index " + std::to_string(link) + " is out of range: robot '" +
                     robot.name() + "' has " + std::to_string(robot.link_count()) + " links");
  }
}

Eigen::Isometry3d placed(const Robot& robot, int link, const Workspace& ws) {
  const auto depth = static_cast<std::size_t>(robot.link_depth(link));
  return Eigen::Isometry3d(ws.prefix[depth]) * robot.link_home(link);
}

}  // namespace

Eigen::Isometry3d frame_pose(const Robot& robot, int link,
                             const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws) {
  check_link(robot, link);
  forward_kinematics(robot, q, ws);
  return placed(robot, link, ws);
}

std::span<const Eigen::Isometry3d> link_poses(const Robot& robot,
                                              const Eigen::Ref<const Eigen::VectorXd>& q,
                                              Workspace& ws) {
  if (ws.link_poses.size() != static_cast<std::size_t>(robot.link_count())) {
    throw InputError("link_poses: the workspace was made for a robot with " +
                     std::to_string(ws.link_poses.size()) + " links, robot '" + robot.name() +
                     "' has " + std::to_string(robot.link_count()));
  }
  forward_kinematics(robot, q, ws);
  for (int l = 0; l < robot.link_count(); ++l) {
    ws.link_poses[static_cast<std::size_t>(l)] = placed(robot, l, ws);
  }
  return ws.link_poses;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> space_jacobian(const Robot& robot, int link,
                                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                                        Workspace& ws) {
  check_link(robot, link);
  forward_kinematics(robot, q, ws);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J =
      Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, robot.dof());
  for (int i = 0; i < robot.link_depth(link); ++i)
    J.col(i) = ws.space_screws[static_cast<std::size_t>(i)];
  return J;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> body_jacobian(const Robot& robot, int link,
                                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                                       Workspace& ws) {
  const Eigen::Matrix<double, 6, Eigen::Dynamic> Js = space_jacobian(robot, link, q, ws);
  return adjoint(inverse_se3(placed(robot, link, ws).matrix())) * Js;
}

}  // namespace screwik
