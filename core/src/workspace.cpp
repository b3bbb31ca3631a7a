#include "screwik/workspace.hpp"

namespace screwik {

Workspace::Workspace(const Robot& robot)
    : joint_transforms(static_cast<std::size_t>(robot.dof()), Eigen::Matrix4d::Identity()),
      prefix(static_cast<std::size_t>(robot.dof()) + 1, Eigen::Matrix4d::Identity()),
      space_screws(static_cast<std::size_t>(robot.dof()), Vector6d::Zero()),
      link_poses(static_cast<std::size_t>(robot.link_count()), Eigen::Isometry3d::Identity()) {}

}  // namespace screwik
