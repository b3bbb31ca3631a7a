// Fuzz target: the reader of `screwik trajectory --poses` (parse_pose_path_csv,
// apps/screwik/pose_path.hpp). Any input is a path of at least two poses, rigid transforms at
// strictly increasing finite times, or an InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "pose_path.hpp"
#include "screwik/error.hpp"
#include "screwik/target_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<screwik::TimedPose> path;
  try {
    path = screwik::cli::parse_pose_path_csv(
        std::string_view(reinterpret_cast<const char*>(data), size), "--poses fuzz.csv");
  } catch (const screwik::InputError&) {
    return 0;
  }
  // The reader's contract (an InputError from the pose check escapes, and is a finding).
  if (path.size() < 2) std::abort();
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!std::isfinite(path[i].t) || (i > 0 && !(path[i].t > path[i - 1].t))) std::abort();
    screwik::accept_target_pose(path[i].pose, false, "again");
  }
  return 0;
}
