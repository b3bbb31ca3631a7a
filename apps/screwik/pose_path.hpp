// A timed path of target poses, the input of `screwik trajectory`: from the built-in letter F
// (letter_f_path.hpp) or from a CSV file `t,x,y,z,qw,qx,qy,qz` (one header line, then one pose per
// line, times strictly increasing, positions in model units, unit quaternions).
#pragma once

#include <string>
#include <vector>

#include "screwik/trajectory.hpp"

namespace screwik::cli {

// Throws InputError naming the file and the line for a missing or wrong header, a line without
// exactly 8 numbers, a non-finite value, a quaternion off unit norm (by more than 1e-6), times
// that do not increase, or fewer than two poses.
std::vector<TimedPose> read_pose_path_csv(const std::string& path);

}  // namespace screwik::cli
