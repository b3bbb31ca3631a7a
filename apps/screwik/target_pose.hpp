// The pose of `screwik solve --pose "x y z qw qx qy qz"`, checked like a targets file's poses
// (accept_target_pose, screwik/target_file.hpp).
#pragma once

#include <vector>

#include "screwik/target_file.hpp"

namespace screwik::cli {

// Quaternions typed or pasted with few digits (0.7071 0 0 0.7071 has norm 0.99998) are normalised
// when their norm is within this of 1; further from 1 they need --orthonormalize.
inline constexpr double kQuaternionNormTolerance = 1e-3;

// Position in model units, rotation as a quaternion (qw qx qy qz). The quaternion is normalised,
// and projection_distance is | |q| - 1 |; a norm further than kQuaternionNormTolerance from 1 is
// an InputError unless `orthonormalize`. Callers say on stderr when they normalised one whose
// norm was further than kRotationTolerance from 1 (normalised_noticeably).
AcceptedPose pose_from_position_quaternion(const std::vector<double>& values, bool orthonormalize);

inline bool normalised_noticeably(const AcceptedPose& pose) {
  return pose.projection_distance > kRotationTolerance;
}

}  // namespace screwik::cli
