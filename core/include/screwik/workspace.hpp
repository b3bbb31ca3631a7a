// Every temporary that kinematics and the objective need, sized once for a robot (Pinocchio's
// Data). One Workspace per thread; after construction nothing here allocates.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "screwik/lie_group.hpp"
#include "screwik/robot.hpp"

namespace screwik {

class Workspace {
 public:
  explicit Workspace(const Robot& robot);

  int dof() const { return static_cast<int>(joint_transforms.size()); }

  // Filled by forward_kinematics (product_of_exponentials.hpp):
  std::vector<Eigen::Matrix4d> joint_transforms;  // e^{[S_i]θ_i}
  std::vector<Eigen::Matrix4d> prefix;  // prefix[i] = e^{[S_1]θ_1}…e^{[S_i−1]θ_i−1}, n+1
  std::vector<Vector6d> space_screws;   // S'_i = Ad(prefix[i]) S_i: the space Jacobian
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();  // T(Θ) = prefix[n] M
  // Filled by link_poses only: every link's frame, indexed like Robot::link_names().
  std::vector<Eigen::Isometry3d> link_poses;
};

}  // namespace screwik
