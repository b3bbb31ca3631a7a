#include "pose_path.hpp"

#include <cmath>
#include <sstream>

#include "screwik/error.hpp"
#include "screwik/input_file.hpp"
#include "target_pose.hpp"

namespace screwik::cli {
namespace {

constexpr char kHeader[] = "t,x,y,z,qw,qx,qy,qz";

std::string without_spaces(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c != ' ' && c != '\t' && c != '\r') out += c;
  }
  return out;
}

}  // namespace

std::vector<TimedPose> parse_pose_path_csv(std::string_view text, const std::string& source) {
  std::istringstream in{std::string(text)};
  std::string line;
  if (!std::getline(in, line) || without_spaces(line) != kHeader) {
    throw InputError(source + ": line 1 must be the header '" + kHeader + "'");
  }
  std::vector<TimedPose> poses;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::string where = source + ": line " + std::to_string(number);
    if (without_spaces(line).empty()) continue;
    std::vector<double> values;
    std::string time;  // the first field as written
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) {
      const std::string text = without_spaces(field);
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (text.empty() || used != text.size() || !std::isfinite(value)) {
        throw InputError(where + ": '" + field + "' is not a finite number");
      }
      if (values.empty()) time = text;
      values.push_back(value);
    }
    if (values.size() != 8) {
      throw InputError(where + ": expected 8 values t,x,y,z,qw,qx,qy,qz, got " +
                       std::to_string(values.size()));
    }
    if (!poses.empty() && values[0] <= poses.back().t) {
      std::ostringstream previous;
      previous.precision(17);
      previous << poses.back().t;
      throw InputError(where + ": time " + time +
                       " does not increase (the pose before has t = " + previous.str() + ")");
    }
    try {
      const std::vector<double> pose(values.begin() + 1, values.end());
      poses.push_back({values[0], pose_from_position_quaternion(pose, false).pose});
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  if (poses.size() < 2) throw InputError(source + ": needs at least two poses");
  return poses;
}

std::vector<TimedPose> read_pose_path_csv(const std::string& path) {
  return parse_pose_path_csv(read_input_file<InputError>(path, "--poses file"), "--poses " + path);
}

}  // namespace screwik::cli
