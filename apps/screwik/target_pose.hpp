// The pose of `screwik solve --pose "x y z qw qx qy qz"`, checked like a targets file's poses
// (accept_target_pose, screwik/target_file.hpp).
#pragma once

#include <vector>

#include "screwik/target_file.hpp"

namespace screwik::cli {

// Position in model units, rotation as a quaternion, which must have norm 1 (to
// kRotationTolerance) unless `orthonormalize` (then it is normalised, and projection_distance is
// | |q| - 1 |).
AcceptedPose pose_from_position_quaternion(const std::vector<double>& values, bool orthonormalize);

}  // namespace screwik::cli
