// A timed path of target poses, the input of `screwik trajectory`: from the built-in letter F
// (letter_f_path.hpp) or from a CSV file `t,x,y,z,qw,qx,qy,qz` (one header line, then one pose per
// line, times strictly increasing, positions in model units, unit quaternions).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "screwik/trajectory.hpp"

namespace screwik::cli {

// The poses of CSV `text`; `source` names it in errors ("--poses path.csv"). Throws InputError
// naming the source and the line for a missing or wrong header, a line without exactly 8 numbers,
// a non-finite value, a quaternion off unit norm (by more than 1e-6), a time that does not
// increase, or fewer than two poses.
std::vector<TimedPose> parse_pose_path_csv(std::string_view text, const std::string& source);

// The poses of the CSV file at `path` (read_input_file: within the input size limit).
std::vector<TimedPose> read_pose_path_csv(const std::string& path);

}  // namespace screwik::cli
