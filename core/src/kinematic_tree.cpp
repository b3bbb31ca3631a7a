#include "screwik/kinematic_tree.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "screwik/error.hpp"
#include "screwik/lie_group.hpp"

namespace screwik {

Eigen::Isometry3d pose_from_vector(const PoseVector& p, const std::string& what) {
  if (!p.allFinite()) throw InputError(what + ": the pose contains NaN or infinity");
  const Eigen::Quaterniond q(p[3], p[4], p[5], p[6]);
  if (std::abs(q.norm() - 1.0) > 1e-6) {
    std::ostringstream out;
    out << what << ": the quaternion [" << p[3] << ", " << p[4] << ", " << p[5] << ", " << p[6]
        << "] has norm " << q.norm() << ", so the pose is not rigid (its norm must be 1 within "
        << "1e-6; the order is x y z qw qx qy qz)";
    throw InputError(out.str());
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = p.head<3>();
  return T;
}

PoseVector pose_to_vector(const Eigen::Matrix4d& T, const std::string& what) {
  if (!T.allFinite()) throw InputError(what + ": the pose contains NaN or infinity");
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const double ortho = orthonormality_error(R);
  if (ortho > 1e-9 || R.determinant() <= 0.0 || T.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    std::ostringstream out;
    out << what << ": the pose is not rigid: ||R^T R - I|| = " << ortho
        << ", det R = " << R.determinant() << ", last row [" << T.row(3)
        << "] (allowed: ||R^T R - I|| <= 1e-9, det R > 0, last row [0 0 0 1])";
    throw InputError(out.str());
  }
  Eigen::Quaterniond q(R);
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  PoseVector p;
  p << T.topRightCorner<3, 1>(), q.w(), q.x(), q.y(), q.z();
  return p;
}

PoseVector identity_pose_vector() {
  PoseVector p;
  p << 0, 0, 0, 1, 0, 0, 0;
  return p;
}

const char* to_string(TreeJointType type) {
  switch (type) {
    case TreeJointType::kRevolute:
      return "revolute";
    case TreeJointType::kPrismatic:
      return "prismatic";
    case TreeJointType::kFixed:
      return "fixed";
    case TreeJointType::kFloating:
      return "floating";
    case TreeJointType::kPlanar:
      return "planar";
  }
  return "unknown";
}

double held_value(const TreeJoint& joint) {
  if (!joint.is_movable()) return 0.0;
  return joint.rest ? *joint.rest : std::clamp(0.0, joint.lower, joint.upper);
}

std::vector<int> leaves_below(const KinematicTree& tree, int link) {
  std::vector<bool> has_child(tree.links.size(), false);
  for (const TreeJoint& j : tree.joints) has_child[static_cast<std::size_t>(j.parent_link)] = true;
  std::vector<int> leaves;
  for (std::size_t leaf = 0; leaf < tree.links.size(); ++leaf) {
    if (has_child[leaf]) continue;
    for (int l = static_cast<int>(leaf); l >= 0;) {
      if (l == link) {
        leaves.push_back(static_cast<int>(leaf));
        break;
      }
      const int j = tree.links[static_cast<std::size_t>(l)].parent_joint;
      l = j < 0 ? -1 : tree.joints[static_cast<std::size_t>(j)].parent_link;
    }
  }
  return leaves;
}

Eigen::Isometry3d TreeJoint::transform(double value) const {
  Eigen::Isometry3d T = pose_from_vector(origin, "joint '" + name + "': origin");
  if (value == 0.0) return T;
  if (type == TreeJointType::kRevolute) {
    T.linear() = T.linear() * exp_so3(axis, value);
  } else if (type == TreeJointType::kPrismatic) {
    T.translation() += T.linear() * (axis * value);
  }
  return T;
}

}  // namespace screwik
