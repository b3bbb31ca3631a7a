// `screwik fk --robot R --q "θ1 … θn" [--json]`: the tool pose T(Θ) of paper eq. 1.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "json_values.hpp"
#include "number_list.hpp"
#include "robot_option.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::cli {
namespace {

struct FkOptions {
  RobotOption robot;
  std::string q;
  bool json = false;
};

int run_fk(const FkOptions& options) {
  const Robot robot = options.robot.load();
  const Eigen::VectorXd q = parse_joint_values(options.q, robot, "--q");
  const Eigen::Matrix4d pose = forward_kinematics(robot, q);
  // FK is defined outside the limits too, but a solver would never return such a q: say so.
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    if (joint.has_limits && (q[i] < joint.lower || q[i] > joint.upper)) {
      std::fprintf(stderr,
                   "screwik: warning: joint %d ('%s') = %g is outside its limits [%g, %g]\n", i + 1,
                   joint.name.c_str(), q[i], joint.lower, joint.upper);
    }
  }
  if (options.json) {
    std::cout << nlohmann::ordered_json{{"pose", pose_to_json(pose)}}.dump() << '\n';
    return 0;
  }
  for (int r = 0; r < 4; ++r) {
    std::printf("%16.10g %16.10g %16.10g %16.10g\n", pose(r, 0), pose(r, 1), pose(r, 2),
                pose(r, 3));
  }
  return 0;
}

}  // namespace

void add_fk_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<FkOptions>();
  CLI::App* command = app.add_subcommand(
      "fk", "forward kinematics: print the 4x4 tool pose T(q) (position in model units)");
  options->robot.add_to(*command);
  command
      ->add_option("--q", options->q,
                   "joint values \"q1 ... qn\": radians (revolute), model units (prismatic)")
      ->required();
  command->add_flag("--json", options->json, "print {\"pose\": [[...], ...]} instead");
  command->callback([options, &exit_code] { exit_code = run_fk(*options); });
}

}  // namespace screwik::cli
