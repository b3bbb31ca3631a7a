// A robot's links and joints as a tree, in the form of URDF: each joint places its child link in
// its parent link's frame by a fixed origin and moves it about (or along) an axis through the
// child frame's origin. A Robot (robot.hpp) is a chain of this tree from a base link to a tip
// link; the other joints are held at their rest values.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace screwik {

// A rigid transform as model files write it: position x y z, then the unit quaternion
// qw qx qy qz (always w first).
using PoseVector = Eigen::Matrix<double, 7, 1>;

// The transform of p; throws InputError, naming `what`, unless p is finite and its quaternion
// has norm 1 within 1e-6 (it is then normalised).
Eigen::Isometry3d pose_from_vector(const PoseVector& p, const std::string& what);
// The position and quaternion (qw ≥ 0) of T; throws InputError, naming `what`, unless T is
// finite and rigid: ‖RᵀR − I‖ ≤ 1e-9, det R > 0, last row [0 0 0 1].
PoseVector pose_to_vector(const Eigen::Matrix4d& T, const std::string& what);
PoseVector identity_pose_vector();

enum class TreeJointType { kRevolute, kPrismatic, kFixed, kFloating, kPlanar };

const char* to_string(TreeJointType type);

struct TreeJoint {
  std::string name;
  TreeJointType type = TreeJointType::kFixed;
  int parent_link = 0;  // indices into KinematicTree::links
  int child_link = 0;
  // The child link's frame in the parent link's frame at joint value 0.
  PoseVector origin = identity_pose_vector();
  // Revolute and prismatic: a unit direction in the child link's frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  bool has_limits = false;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  // The value held when the joint is on no chain; unset: 0 clamped into the limits. A floating or
  // planar joint off the chain is held at identity.
  std::optional<double> rest;

  bool is_movable() const {
    return type == TreeJointType::kRevolute || type == TreeJointType::kPrismatic;
  }
  // origin · motion(value): the child link's frame in the parent link's frame (identity motion
  // for fixed, floating and planar joints).
  Eigen::Isometry3d transform(double value) const;
};

// The value a joint is held at off the chain: its rest value, else 0 clamped into its limits (0
// for a fixed, floating or planar joint).
double held_value(const TreeJoint& joint);

struct Link {
  std::string name;
  int parent_joint = -1;  // index into KinematicTree::joints; -1 for the root
};

// links[0] is the root; every other link has one parent joint, and a joint's parent link comes
// before its child link in `links`. Robot's constructor checks this.
struct KinematicTree {
  std::vector<Link> links;
  std::vector<TreeJoint> joints;
};

// The links with no child below `link` (itself when it has none), in the order of `links`.
std::vector<int> leaves_below(const KinematicTree& tree, int link);

}  // namespace screwik
