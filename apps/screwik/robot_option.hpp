// `--robot <name|file> [--base LINK --tip LINK] [--tool POSE] [--base-pose POSE]`, accepted by
// every command that needs a robot.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "screwik/robot.hpp"

namespace screwik::cli {

struct RobotOption {
  std::string robot;
  std::string base;       // URDF only: the chain's first link
  std::string tip;        // URDF only: the chain's last link
  std::string tool;       // "x y z qw qx qy qz": Robot::with_tool
  std::string base_pose;  // "x y z qw qx qy qz": Robot::with_base

  void add_to(CLI::App& command);
  // A built-in name, a JSON model file, or a URDF file (screwik/urdf.hpp: lengths in metres),
  // with the offsets applied. Throws ModelError (an unknown name lists the built-in robots) or
  // InputError (an offset that is not 7 numbers or not rigid). When a model with a tree was
  // loaded without --tip, says on stderr which chain was taken.
  Robot load() const;
};

// "x y z qw qx qy qz" as a pose; throws InputError naming `option`.
PoseVector parse_pose_vector(const std::string& text, const std::string& option);

}  // namespace screwik::cli
