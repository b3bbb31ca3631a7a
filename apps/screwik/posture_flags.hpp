// The command-line flags of the posture objective (screwik/posture.hpp), shared by `screwik solve`
// and `screwik trajectory`: --posture, --preferred, --posture-weights and --max-posture-steps.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "screwik/posture.hpp"
#include "screwik/robot.hpp"

namespace screwik::cli {

struct PostureFlags {
  std::string kind = to_string(PostureKind::kNone);
  std::string preferred, weights;
  int max_steps = PostureOptions{}.max_steps;

  // Adds the four flags to `command`.
  void add_to(CLI::App& command);
  // The posture options for `robot`. Throws InputError naming the flag for a vector of the wrong
  // size or with a bad value, or for --preferred / --posture-weights without --posture preferred.
  PostureOptions options(const Robot& robot) const;
};

}  // namespace screwik::cli
