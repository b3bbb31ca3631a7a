// Forward kinematics by the space form of the product of exponentials (paper eq. 1) and the
// space Jacobian (Modern Robotics §5.1.1).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

#include "screwik/robot.hpp"
#include "screwik/workspace.hpp"

namespace screwik {

// T(Θ) = e^{[S_1]θ_1} … e^{[S_n]θ_n} M. Fills ws.joint_transforms, ws.prefix, ws.space_screws and
// ws.pose; returns ws.pose. q must have robot.dof() entries (not checked here: the hot path).
const Eigen::Matrix4d& forward_kinematics(const Robot& robot,
                                          const Eigen::Ref<const Eigen::VectorXd>& q,
                                          Workspace& ws);

// Composes rigid transforms: out = a·b, the rotation and translation blocks only (the last rows
// are [0 0 0 1]), about half the work of a 4×4 product.
void compose_rigid(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, Eigen::Matrix4d& out);

// Convenience form that allocates its own workspace and checks q.
Eigen::Matrix4d forward_kinematics(const Robot& robot, const Eigen::VectorXd& q);

// The 6×n space Jacobian J_s(Θ) (columns S'_i, angular part first), after forward_kinematics.
void space_jacobian(const Workspace& ws, Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J);

// Link frames, in the world frame (base offset included; the tool offset applies to the tool
// alone). A link below the first k chain joints is at prefix[k] · link_home(link). Each of these
// runs forward_kinematics on ws; link indices are Robot::link_index's, and one out of range
// throws InputError. q is not checked, as above.
Eigen::Isometry3d frame_pose(const Robot& robot, int link,
                             const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws);
// Every link at once, indexed like Robot::link_names(); valid until the next call with ws.
std::span<const Eigen::Isometry3d> link_poses(const Robot& robot,
                                              const Eigen::Ref<const Eigen::VectorXd>& q,
                                              Workspace& ws);
// The 6×dof Jacobians of a link's frame: the space form (columns S'_i of the chain joints above
// the link, zero for the others) and the body form Ad(T_link⁻¹) J_s.
Eigen::Matrix<double, 6, Eigen::Dynamic> space_jacobian(const Robot& robot, int link,
                                                        const Eigen::Ref<const Eigen::VectorXd>& q,
                                                        Workspace& ws);
Eigen::Matrix<double, 6, Eigen::Dynamic> body_jacobian(const Robot& robot, int link,
                                                       const Eigen::Ref<const Eigen::VectorXd>& q,
                                                       Workspace& ws);

}  // namespace screwik
