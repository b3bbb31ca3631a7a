#include "posture_flags.hpp"

#include "number_list.hpp"
#include "screwik/error.hpp"
#include "solver_flags.hpp"

namespace screwik::cli {

void PostureFlags::add_to(CLI::App& command) {
  command
      .add_option("--posture", kind,
                  "secondary objective once the goal is met, in the goal's null space: "
                  "preferred (weighted distance to --preferred, Liegeois' 1/range^2 weights by "
                  "default) or manipulability (increased)")
      ->check(CLI::IsMember(posture_kind_names()))
      ->capture_default_str();
  command.add_option("--preferred", preferred,
                     "--posture preferred: the configuration \"q1 ... qn\" (default: mid-limits)");
  command.add_option("--posture-weights", weights,
                     "--posture preferred: the weights \"w1 ... wn\" >= 0 (default: 1/range^2, 0 "
                     "without limits)");
  command.add_option("--max-posture-steps", max_steps, "the null-space steps tried at most")
      ->check(options_rule<SolverOptions, int>(
          [](SolverOptions& o, int v) { o.posture.max_steps = v; }))
      ->capture_default_str();
}

PostureOptions PostureFlags::options(const Robot& robot) const {
  PostureOptions options;
  options.kind = *parse_posture_kind(kind);
  options.max_steps = max_steps;
  if (options.kind != PostureKind::kPreferred && (!preferred.empty() || !weights.empty())) {
    throw InputError("--preferred and --posture-weights go with --posture preferred");
  }
  if (!preferred.empty()) options.preferred = parse_joint_values(preferred, robot, "--preferred");
  if (!weights.empty()) options.weights = parse_joint_values(weights, robot, "--posture-weights");
  const std::string problem = posture_problem(robot, options);
  if (!problem.empty()) throw InputError("--posture: " + problem);
  return options;
}

}  // namespace screwik::cli
