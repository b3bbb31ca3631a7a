// The command-line flags of bounded and weighted goals (goal.hpp), shared by `screwik solve` and
// `screwik compare`: --bounds, --bounds-frame, --weights and --weights-frame.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <optional>
#include <string>

#include "screwik/goal.hpp"

namespace screwik::cli {

// Six numbers "bx by bz brx bry brz", each >= 0 or inf (free). Throws InputError naming `option`
// and the entry otherwise.
Vector6d parse_bounds(const std::string& text, const std::string& option);
// Six finite numbers >= 0 "wx wy wz wrx wry wrz". Throws InputError naming `option` and the entry
// otherwise.
Vector6d parse_weights(const std::string& text, const std::string& option);

struct LogGoalFlags {
  std::string bounds, weights;
  std::string bounds_frame, weights_frame;  // empty: tool

  // Adds the four flags to `command`.
  void add_to(CLI::App& command);
  // The goal kind the flags ask for (bounded with --bounds, weighted with --weights), or nullopt.
  // Throws InputError when both are given, or a frame without its flag.
  std::optional<GoalKind> kind() const;
  // The bounded or weighted goal at `pose`, as kind() says. Throws InputError when `goal` is not
  // the kind the flags give (e.g. --goal bounded without --bounds), naming the flag.
  Goal make(GoalKind goal, const Eigen::Matrix4d& pose) const;
};

}  // namespace screwik::cli
