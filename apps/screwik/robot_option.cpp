#include "robot_option.hpp"

#include <iostream>

#include "number_list.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"

namespace screwik::cli {

void RobotOption::add_to(CLI::App& command) {
  command
      .add_option("--robot", robot,
                  "a built-in robot (3r, scara, 3p, ur5, stanford, wam7r), a JSON model file, or a "
                  "URDF file")
      ->required();
  command.add_option("--base", base, "URDF: the link the chain starts from (default: the root)");
  command.add_option("--tip", tip,
                     "URDF: the link the chain ends at, the tool (default: the one leaf below "
                     "the base; `screwik info` lists the links)");
  command.add_option("--tool", tool,
                     "the tool offset from the tip link, \"x y z qw qx qy qz\" (model units)");
  command.add_option("--base-pose", base_pose,
                     "the base link's pose in the world frame, \"x y z qw qx qy qz\" (model "
                     "units); goals and poses are then in the world frame");
}

PoseVector parse_pose_vector(const std::string& text, const std::string& option) {
  const std::vector<double> values = parse_number_list(text, option);
  if (values.size() != 7) {
    throw InputError(option + " takes 7 numbers \"x y z qw qx qy qz\", got " +
                     std::to_string(values.size()));
  }
  PoseVector p;
  for (int i = 0; i < 7; ++i) p[i] = values[static_cast<std::size_t>(i)];
  pose_from_vector(p, option);
  return p;
}

Robot RobotOption::load() const {
  Robot loaded = load_robot(robot, base, tip);
  if (loaded.has_tree() && loaded.tip_is_the_one_leaf()) {
    const std::vector<std::string>& links = loaded.link_names();
    std::string joints;
    for (const Joint& j : loaded.joints()) joints += (joints.empty() ? "" : ", ") + j.name;
    std::cerr << "screwik: chain from link '" << links[static_cast<std::size_t>(loaded.base_link())]
              << "' to link '" << links[static_cast<std::size_t>(loaded.tip_link())] << "' (joints "
              << joints << ")\n";
  }
  if (!tool.empty()) loaded = loaded.with_tool(parse_pose_vector(tool, "--tool"));
  if (!base_pose.empty()) loaded = loaded.with_base(parse_pose_vector(base_pose, "--base-pose"));
  return loaded;
}

}  // namespace screwik::cli
