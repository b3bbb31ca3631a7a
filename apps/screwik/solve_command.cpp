// `screwik solve`: inverse kinematics for a targets file (JSON in, JSON out) or for one pose given
// on the command line (a readable answer).
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>

#include "commands.hpp"
#include "json_values.hpp"
#include "log_goal_flags.hpp"
#include "number_list.hpp"
#include "posture_flags.hpp"
#include "progress_bar.hpp"
#include "robot_option.hpp"
#include "screwik/backends.hpp"
#include "screwik/error.hpp"
#include "screwik/goal.hpp"
#include "screwik/objective.hpp"
#include "screwik/output_file.hpp"
#include "screwik/target_file.hpp"
#include "solver_flags.hpp"
#include "target_pose.hpp"

namespace screwik::cli {
namespace {

using json = nlohmann::ordered_json;

struct SolveCommandOptions {
  RobotOption robot;
  std::string targets;
  std::string pose;
  std::string goal;  // empty: as the one-off flags say
  std::string position;
  std::string axis;
  std::string direction;
  std::string seed;
  std::string consistency_limits;
  std::string backend = default_solver_chain();
  std::string output;
  bool trace = false;
  bool orthonormalize = false;
  bool all = false;
  LogGoalFlags log_goal;
  SolverFlags solver;
  PostureFlags posture;
};

json solutions_to_json(std::span<const Solution> solutions) {
  json out = json::array();
  for (const Solution& solution : solutions) {
    out.push_back({{"q", vector_to_json(solution.q)},
                   {"err_rot", solution.err_rot},
                   {"err_pos", solution.err_pos}});
  }
  return out;
}

json result_to_json(const SolveResult& result, bool with_trace) {
  json out = {{"q", vector_to_json(result.q)},
              {"status", to_string(result.status)},
              {"iterations", result.iterations},
              {"f", result.f},
              {"err_rot", result.err_rot},
              {"err_angle", result.err_angle},
              {"err_pos", result.err_pos},
              {"time_us", result.elapsed_us},
              {"backend", result.backend},
              {"restart", result.restart},
              {"message", result.message},
              {"selected_by", to_string(result.selected_by)},
              {"solutions_seen", result.solutions_seen},
              {"posture_steps", result.posture_steps},
              {"rejected_by_accept", result.rejected_by_accept},
              {"rejected_by_limits", result.rejected_by_limits}};
  out["goal"] = result.goal_label;
  if (with_trace) {
    json trace = json::array();
    for (const TraceEntry& entry : result.trace) {
      trace.push_back({{"iteration", entry.iteration},
                       {"f", entry.f},
                       {"err_rot", entry.err_rot},
                       {"err_pos", entry.err_pos},
                       {"time_us", entry.elapsed_us},
                       {"step", to_string(entry.step)}});
    }
    out["trace"] = std::move(trace);
  }
  return out;
}

std::string q_argument(const Eigen::VectorXd& values) {
  std::string q;
  for (double value : values) {
    char item[32];
    std::snprintf(item, sizeof item, "%s%.17g", q.empty() ? "" : " ", value);
    q += item;
  }
  return q;
}

void print_readable(const Robot& robot, const std::string& solver, const SolveResult& result,
                    std::span<const Solution> solutions, bool all) {
  const std::string unit = robot.length_unit().empty() ? "model units" : robot.length_unit();
  std::printf(
      "%s, solver %s, goal %s: %s after %d iterations in %.1f us (backend %s, restart %d)\n",
      robot.name().c_str(), solver.c_str(), result.goal_label.c_str(), to_string(result.status),
      result.iterations, result.elapsed_us, result.backend.c_str(), result.restart);
  if (!result.message.empty()) std::printf("  %s\n", result.message.c_str());
  std::printf("  selected by %s among %d distinct solution(s) seen\n",
              to_string(result.selected_by), result.solutions_seen);
  if (result.posture_steps > 0) {
    std::printf("  posture: %d null-space step(s) kept\n", result.posture_steps);
  }
  if (result.rejected_by_limits > 0 || result.rejected_by_accept > 0) {
    std::printf(
        "  refused: %d converged candidate(s) outside the consistency limits, %d by accept\n",
        result.rejected_by_limits, result.rejected_by_accept);
  }
  std::printf("  Err_R = %.3g (an angle of %.3g rad), Err_P = %.3g %s\n", result.err_rot,
              result.err_angle, result.err_pos, unit.c_str());
  for (int i = 0; i < result.q.size() && i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    std::printf("  %-12s %+.12f %s\n", joint.name.c_str(), result.q[i],
                joint.is_revolute() ? "rad" : unit.c_str());
  }
  std::printf("  --q \"%s\"\n", q_argument(result.q).c_str());
  if (!all) return;
  std::printf("  all %zu distinct solutions:\n", solutions.size());
  for (const Solution& solution : solutions) {
    std::printf("    --q \"%s\"  (Err_R %.3g, Err_P %.3g)\n", q_argument(solution.q).c_str(),
                solution.err_rot, solution.err_pos);
  }
}

// Writes {"backend": …, "results": [ … ], "robot": …} one result at a time (a line each), so that
// a run over a million targets never holds all its results; the keys come in the order
// nlohmann's dump gives them. A file is streamed into its temporary file (OutputFile), which
// replaces `path` only once finished.
class ResultsWriter {
 public:
  // To `path`, or to stdout when it is empty.
  ResultsWriter(const std::string& path, const std::string& robot, const std::string& backend)
      : robot_(robot) {
    if (!path.empty()) {
      file_.emplace(path);
      out_ = &file_->stream();
    }
    *out_ << "{\n  \"backend\": " << json(backend).dump() << ",\n  \"results\": [";
  }

  void add(const json& result) {
    *out_ << (first_ ? "\n    " : ",\n    ") << result.dump();
    first_ = false;
  }

  void finish() {
    *out_ << "\n  ],\n  \"robot\": " << json(robot_).dump() << "\n}\n";
    if (file_) {
      file_->commit();
    } else if (!out_->flush()) {
      throw InputError("failed writing the results to stdout");
    }
  }

 private:
  std::optional<OutputFile> file_;
  std::ostream* out_ = &std::cout;
  std::string robot_;
  bool first_ = true;
};

// The goal of a one-off solve: --goal, or the one its flags make (--pose: pose, bounded with
// --bounds, weighted with --weights; --position with --direction: axis; --position alone:
// position). Throws InputError when a flag does not go with the goal.
GoalKind one_off_goal(const SolveCommandOptions& options) {
  const bool pose = !options.pose.empty(), position = !options.position.empty(),
             axis = !options.axis.empty(), direction = !options.direction.empty();
  const std::optional<GoalKind> log_goal = options.log_goal.kind();
  const GoalKind goal = !options.goal.empty() ? *parse_goal_kind(options.goal)
                        : pose                ? log_goal.value_or(GoalKind::kPose)
                        : direction || axis   ? GoalKind::kAxis
                                              : GoalKind::kPosition;
  const std::string named = std::string("--goal ") + to_string(goal);
  const auto require = [&](bool given, const char* flag) {
    if (!given) throw InputError(named + " needs " + flag);
  };
  const auto refuse = [&](bool given, const char* flag) {
    if (given) throw InputError(std::string(flag) + " does not go with " + named);
  };
  switch (goal) {
    case GoalKind::kPose:
    case GoalKind::kOrientation:
    case GoalKind::kBounded:
    case GoalKind::kWeighted:
      require(pose, "--pose \"x y z qw qx qy qz\"");
      refuse(position, "--position");
      break;
    case GoalKind::kPosition:
      require(position, "--position \"x y z\"");
      refuse(pose, "--pose");
      break;
    case GoalKind::kAxis:
      require(position, "--position \"x y z\"");
      require(direction, "--direction \"dx dy dz\"");
      refuse(pose, "--pose");
      break;
  }
  if (goal != GoalKind::kAxis) {
    refuse(axis, "--axis");
    refuse(direction, "--direction");
  }
  if (goal != GoalKind::kBounded && goal != GoalKind::kWeighted && log_goal) {
    refuse(true, *log_goal == GoalKind::kBounded ? "--bounds" : "--weights");
  }
  return goal;
}

// The one target of a one-off solve.
Target one_off_target(const SolveCommandOptions& options, GoalKind goal) {
  Target target{Eigen::Matrix4d::Identity(), std::nullopt, std::nullopt};
  if (goal == GoalKind::kPose || goal == GoalKind::kOrientation || goal == GoalKind::kBounded ||
      goal == GoalKind::kWeighted) {
    const std::vector<double> values = parse_number_list(options.pose, "--pose");
    const AcceptedPose accepted = pose_from_position_quaternion(values, options.orthonormalize);
    target.pose = accepted.pose;
    if (normalised_noticeably(accepted)) {
      std::fprintf(stderr, "screwik: normalised the --pose quaternion (its norm was %.9g)\n",
                   Eigen::Map<const Eigen::Vector4d>(values.data() + 3).norm());
    }
    // For an orientation, the quaternion gives the rotation; the position is ignored.
    if (goal == GoalKind::kOrientation) {
      target.goal = Goal::orientation(accepted.pose.topLeftCorner<3, 3>());
      target.pose = target.goal->pose();
    } else if (goal != GoalKind::kPose) {
      target.goal = options.log_goal.make(goal, accepted.pose);
    }
    return target;
  }
  const Eigen::Vector3d position = parse_vector3(options.position, "--position");
  target.goal = goal == GoalKind::kPosition
                    ? Goal::position(position)
                    : Goal::axis(position,
                                 options.axis.empty() ? Eigen::Vector3d::UnitZ()
                                                      : parse_unit_vector(options.axis, "--axis"),
                                 parse_unit_vector(options.direction, "--direction"));
  target.pose = target.goal->pose();
  return target;
}

int run_solve(const SolveCommandOptions& options) {
  const bool one_off = !options.pose.empty() || !options.position.empty();
  if (options.targets.empty() == !one_off) {
    throw InputError(
        "give exactly one of --targets FILE, --pose \"x y z qw qx qy qz\" and --position "
        "\"x y z\"");
  }
  if (!options.seed.empty() && !one_off) {
    throw InputError(
        "--seed goes with --pose or --position; a targets file gives each target's "
        "\"seed\"");
  }
  if (!one_off && (!options.goal.empty() || !options.axis.empty() || !options.direction.empty() ||
                   options.log_goal.kind())) {
    throw InputError(
        "--goal, --axis, --direction, --bounds and --weights go with a one-off solve (--pose or "
        "--position); a targets file gives each target's goal by its fields");
  }
  const Robot robot = options.robot.load();
  SolverOptions solver_options = options.solver.options(SolverOptions{}.tol_rot, std::nullopt);
  solver_options.record_trace = options.trace;
  solver_options.posture = options.posture.options(robot);
  if (!options.consistency_limits.empty()) {
    const std::vector<double> limits = parse_number_list(
        options.consistency_limits, "--consistency-limits", Infinities::kAccepted);
    solver_options.consistency_limits =
        Eigen::Map<const Eigen::VectorXd>(limits.data(), static_cast<Eigen::Index>(limits.size()));
    const std::string problem =
        consistency_limits_problem(robot, solver_options.consistency_limits);
    if (!problem.empty()) throw InputError("--consistency-limits: " + problem);
  }
  const Solver solver =
      make_checked_solver(options.backend, robot, options.solver.backend_settings());

  TargetFile file;
  if (one_off) {
    Target target = one_off_target(options, one_off_goal(options));
    if (!options.seed.empty()) target.seed = parse_joint_values(options.seed, robot, "--seed");
    file.targets.push_back(std::move(target));
  } else {
    file = read_target_file(options.targets, robot, options.orthonormalize);
  }
  if (options.orthonormalize && !one_off) {
    std::fprintf(stderr,
                 "screwik: --orthonormalize: projected %zu target rotation(s) onto SO(3); largest "
                 "move ||R_projected - R_given||_F = %.3g (target %d)\n",
                 file.targets.size(), file.largest_projection, file.largest_projection_target + 1);
  }

  const std::unique_ptr<Solver::Workspace> workspace = solver.make_workspace(robot);
  SolveResult result;
  const auto solve = [&](const Target& target) {
    const Objective objective(robot, target.goal_to_reach());
    const Eigen::VectorXd seed = target.seed.value_or(robot.nominal_configuration());
    if (options.all) {
      solver.solve_all(objective, seed, solver_options, *workspace, result);
    } else {
      solver.solve(objective, seed, solver_options, *workspace, result);
    }
  };
  const auto result_json = [&] {
    json out = result_to_json(result, options.trace);
    if (options.all) out["solutions"] = solutions_to_json(workspace->found_solutions());
    return out;
  };
  if (one_off) {
    solve(file.targets.front());
    // A goal or seed the chain cannot take has no answer to print: its reason is the error.
    if (result.status == SolveStatus::kInvalidInput) throw InputError(result.message);
    print_readable(robot, solver.name(), result, workspace->found_solutions(), options.all);
    if (!options.output.empty()) {
      ResultsWriter writer(options.output, robot.name(), solver.name());
      writer.add(result_json());
      writer.finish();
    }
    return result.converged() ? kExitSuccess : kExitPoseNotReached;
  }
  ResultsWriter writer(options.output, robot.name(), solver.name());
  ProgressBar progress(static_cast<int>(file.targets.size()), "solve");
  for (std::size_t k = 0; k < file.targets.size(); ++k) {
    solve(file.targets[k]);
    writer.add(result_json());
    progress.update(static_cast<int>(k + 1));
  }
  writer.finish();
  return kExitSuccess;
}

}  // namespace

void add_solve_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SolveCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "solve", "inverse kinematics for the poses of a targets file, or for one --pose");
  options->robot.add_to(*command);
  CLI::Option* targets = command->add_option(
      "--targets", options->targets,
      "JSON file {\"targets\": [{\"pose\": 4x4, \"seed\": [...] (optional)}]}; a target "
      "may be a \"position\", a \"rotation\" or a \"position\" with "
      "\"axis\" and \"direction\" instead");
  CLI::Option* pose = command->add_option(
      "--pose", options->pose, "one pose \"x y z qw qx qy qz\" (model units, unit quaternion)");
  targets->excludes(pose);
  command
      ->add_option("--goal", options->goal,
                   "one-off goal: pose (--pose), position (--position), orientation (the --pose "
                   "quaternion; its position ignored), axis (--position, --axis, --direction), "
                   "bounded (--pose, --bounds) or weighted (--pose, --weights); default: the one "
                   "the flags make")
      ->check(CLI::IsMember(goal_kind_names()));
  command->add_option("--position", options->position,
                      "a position goal \"x y z\" (model units), or the position of an axis goal");
  command->add_option("--axis", options->axis,
                      "axis goal: the tool-frame unit axis \"ax ay az\" (default 0 0 1)");
  command->add_option(
      "--direction", options->direction,
      "axis goal: the base-frame unit direction \"dx dy dz\" the axis points along");
  options->log_goal.add_to(*command);
  command->add_option("--seed", options->seed,
                      "with --pose: the initial guess \"q1 ... qn\" (default: mid-limits, 0 for "
                      "continuous joints)");
  command->add_option("--consistency-limits", options->consistency_limits,
                      "bounds \"c1 ... cn\" >= 0 on |q - seed| per joint (rad, model units for "
                      "prismatic joints; inf: free): restarts are drawn within them and solutions "
                      "outside them refused (status rejected when all are)");
  command
      ->add_option("--backend", options->backend,
                   "a backend or a fallback chain a+b+c (see `screwik backends`)")
      ->capture_default_str();
  command->add_option("--output", options->output, "write the results JSON here (default: stdout)");
  command->add_flag("--trace", options->trace, "record every iteration in the results");
  command->add_flag("--all", options->all,
                    "search the whole budget (as --select other than first) and add every "
                    "distinct converged solution to each result as \"solutions\"");
  command->add_flag("--orthonormalize", options->orthonormalize,
                    "project target rotations onto SO(3) (SVD) instead of rejecting those off it");
  options->solver.add_to(*command, "seed of the restart generator (restart k uses its k-th seed)");
  options->posture.add_to(*command);
  // SolverOptions{}'s defaults; with no time budget the answer does not depend on the machine.
  command->footer(
      "Defaults: --tol-rot 1e-9, --tol-pos 1e-9 L (L: the robot's length scale), up to " +
      std::to_string(SolverOptions{}.max_restarts) +
      " restarts, no time budget (--select other than first and --all: " +
      std::to_string(static_cast<int>(kDefaultSearchBudgetMs)) +
      " ms). Exit status 3 when --pose or --position is not reached (status time_limit, stopped, "
      "rejected, …), 1 when the backend cannot take its goal; with --targets 0 even when a target "
      "is not reached: each result has its status.");
  command->callback([options, &exit_code] { exit_code = run_solve(*options); });
}

}  // namespace screwik::cli
