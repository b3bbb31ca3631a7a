#include "target_pose.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "screwik/error.hpp"

namespace screwik::cli {

AcceptedPose pose_from_position_quaternion(const std::vector<double>& values, bool orthonormalize) {
  if (values.size() != 7) {
    throw InputError("--pose takes 7 values \"x y z qw qx qy qz\", got " +
                     std::to_string(values.size()));
  }
  const Eigen::Quaterniond given(values[3], values[4], values[5], values[6]);
  const double norm = given.norm();
  char message[192];
  if (norm == 0.0) throw InputError("--pose: the quaternion (qw qx qy qz) is zero");
  if (!std::isfinite(norm)) {
    throw InputError("--pose: the quaternion (qw qx qy qz) is not finite");
  }
  if (std::abs(norm - 1.0) > kQuaternionNormTolerance && !orthonormalize) {
    std::snprintf(message, sizeof message,
                  "--pose: the quaternion has norm %.9g, not 1 (to %g); pass --orthonormalize to "
                  "normalise it",
                  norm, kQuaternionNormTolerance);
    throw InputError(message);
  }
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topRightCorner<3, 1>() << values[0], values[1], values[2];
  // For a quaternion, the projection onto the rotations is normalisation (q/|q| is the closest
  // unit quaternion); how far it moved is | |q| - 1 |.
  pose.topLeftCorner<3, 3>() = given.normalized().toRotationMatrix();
  AcceptedPose accepted = accept_target_pose(pose, orthonormalize, "--pose");
  accepted.projection_distance = std::abs(norm - 1.0);
  return accepted;
}

}  // namespace screwik::cli
