// `screwik compare`: the same targets from the same seeds for every backend or chain in one run,
// following the benchmark protocol (docs/benchmark.md), with success decided by screwik's FK.
#include <algorithm>
#include <cctype>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "comparison.hpp"
#include "comparison_plot.hpp"
#include "comparison_report.hpp"
#include "log_goal_flags.hpp"
#include "machine_description.hpp"
#include "number_list.hpp"
#include "progress_bar.hpp"
#include "robot_option.hpp"
#include "screwik/backends.hpp"
#include "screwik/comparison.hpp"
#include "screwik/error.hpp"
#include "screwik/goal.hpp"
#include "screwik/random_targets.hpp"
#include "screwik/registry.hpp"
#include "screwik/target_file.hpp"
#include "solver_flags.hpp"

namespace screwik::cli {
namespace {

// The peer every comparison is measured against when it is built: KDL's joint-limited
// Newton–Raphson, the solver of TRAC-IK's published baseline.
constexpr char kPeer[] = "kdl-nr-jl";
// NR_JL takes only the pose; for position, orientation and weighted goals the peer is KDL's LMA
// with the task-space weights of the goal (as TRAC-IK's users ask KDL for a position).
constexpr char kGoalPeer[] = "kdl-lma";
// Compared by default after the default chain, when registered: screwik's own backends
// (backends/native/), then the fastest backend of each peer library (README, "Backends").
constexpr const char* kDefaultBackends[] = {"lm",   "niccd",       "nr",      "ccd",
                                            "iccd", "nlopt-lbfgs", "ceres-lm"};

struct CompareOptions {
  RobotOption robot;
  std::string targets = "1000";
  std::string backends;
  bool backends_given = false;  // else the defaults
  std::string start = "nominal";
  std::string tolerance = "standard";
  std::string goal = "pose";
  std::string axis;
  std::string format = "table";
  std::string plot;
  bool orthonormalize = false;
  LogGoalFlags log_goal;
  SolverFlags solver;
};

// Whether `backend` is registered and takes the goal (Backend::goal_problem).
bool takes_goal(const std::string& backend, GoalKind goal) {
  const BackendRegistry& registry = BackendRegistry::global();
  return registry.contains(backend) && registry.make(backend)->goal_problem(goal).empty();
}

// The peer of a goal: KDL's NR_JL when it takes the goal (the pose), else its LMA when it does,
// else none.
std::string peer_of(GoalKind goal) {
  for (const char* peer : {kPeer, kGoalPeer}) {
    if (takes_goal(peer, goal)) return peer;
  }
  return {};
}

std::vector<std::string> default_backends(GoalKind goal) {
  std::vector<std::string> names = {default_solver_chain()};
  for (const char* name : kDefaultBackends) {
    if (takes_goal(name, goal) && std::find(names.begin(), names.end(), name) == names.end()) {
      names.emplace_back(name);
    }
  }
  const std::string peer = peer_of(goal);
  if (!peer.empty()) names.push_back(peer);
  return names;
}

std::vector<std::string> split_backends(const std::string& text) {
  if (std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c); })) {
    throw InputError("--backends: no backend given (leave the flag out for the defaults)");
  }
  std::vector<std::string> names;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    std::string name = text.substr(begin, end - begin);
    name.erase(
        std::remove_if(name.begin(), name.end(), [](unsigned char c) { return std::isspace(c); }),
        name.end());
    if (name.empty()) throw InputError("--backends: empty entry in '" + text + "'");
    names.push_back(name);
    begin = end + 1;
  }
  return names;
}

// Whether --targets gives a count rather than a file: an integer, signed or not. A file of such a
// name is written ./-5.
bool is_count(const std::string& text) {
  const std::size_t digits = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  return text.size() > digits && std::all_of(text.begin() + digits, text.end(),
                                             [](unsigned char c) { return std::isdigit(c); });
}

// The count --targets gives; throws InputError unless it is from 1 to 999,999,999.
int target_count(const std::string& text) {
  const bool in_range = text[0] != '-' && text.size() - (text[0] == '+') <= 9;
  const int count = in_range ? std::stoi(text) : 0;
  if (count < 1) {
    throw InputError("--targets: give a count from 1 to 999999999, or a targets file, got '" +
                     text + "'");
  }
  return count;
}

int run_compare(const CompareOptions& options) {
  const Robot robot = options.robot.load();
  const InitialGuess start =
      options.start == "random" ? InitialGuess::kRandom : InitialGuess::kNominal;
  const ComparisonTolerance tolerance = comparison_tolerance(
      options.tolerance, robot, options.solver.rotation_tolerance(), options.solver.tol_pos);
  SolverOptions solver_options = options.solver.options(tolerance.rot, tolerance.pos);
  solver_options.random_seed = restart_seed(options.solver.random_seed);
  const BackendSettings settings = options.solver.backend_settings();

  const GoalKind goal = *parse_goal_kind(options.goal);
  const std::vector<std::string> names =
      options.backends_given ? split_backends(options.backends) : default_backends(goal);
  const std::vector<BackendSettings> chain_settings = settings_per_chain(settings, names);
  std::vector<Solver> solvers;
  for (std::size_t c = 0; c < names.size(); ++c) {
    solvers.push_back(make_checked_solver(names[c], robot, chain_settings[c]));
  }

  std::vector<Target> targets;
  std::string targets_source = "random";
  if (is_count(options.targets)) {
    targets =
        random_targets(robot, target_count(options.targets), options.solver.random_seed, start);
    const Eigen::Vector3d axis =
        options.axis.empty() ? Eigen::Vector3d::UnitZ() : parse_unit_vector(options.axis, "--axis");
    const std::optional<GoalKind> log_goal = options.log_goal.kind();
    if (goal == GoalKind::kBounded || goal == GoalKind::kWeighted) {
      for (Target& target : targets) target.goal = options.log_goal.make(goal, target.pose);
    } else if (log_goal) {
      throw InputError(std::string(*log_goal == GoalKind::kBounded ? "--bounds" : "--weights") +
                       " goes with --goal " + to_string(*log_goal));
    } else if (goal != GoalKind::kPose) {
      for (Target& target : targets) target.goal = Goal::met_by(goal, target.pose, axis);
    }
  } else {
    if (goal != GoalKind::kPose || !options.axis.empty() || options.log_goal.kind()) {
      throw InputError(
          "--goal, --axis, --bounds and --weights go with random targets (--targets N); a "
          "targets file gives each target's goal by its fields");
    }
    targets = read_target_file(options.targets, robot, options.orthonormalize).targets;
    fill_missing_seeds(robot, targets, options.solver.random_seed, start);
    targets_source = options.targets;
  }

  std::vector<BackendRun> runs;
  {
    ProgressBar progress(static_cast<int>(targets.size()), "compare " + robot.name());
    runs = run_comparison(
        robot, targets, solvers, solver_options, tolerance.bounds(),
        [&](std::size_t done, std::size_t) { progress.update(static_cast<int>(done)); });
  }

  ComparisonReport report;
  report.robot = robot.name();
  report.dof = robot.dof();
  report.targets_source = targets_source;
  report.targets = static_cast<int>(targets.size());
  report.random_seed = options.solver.random_seed;
  report.start = options.start;
  report.goal = is_count(options.targets) ? options.goal : "file";
  report.tolerance = tolerance;
  report.options = solver_options;
  const std::string peer = peer_of(goal);
  if (!peer.empty() && std::find(names.begin(), names.end(), peer) != names.end()) {
    report.peer = peer;
  }
  report.machine = machine_description();
  report.build_type = build_type();
  for (const BackendRun& run : runs) report.backends.push_back(summarize(run));

  if (options.format == "json") {
    std::cout << report_to_json(report).dump(2) << '\n';
  } else if (options.format == "csv") {
    print_csv(report, std::cout);
  } else {
    print_table(report, options.format == "markdown" ? TableStyle::kMarkdown : TableStyle::kAligned,
                std::cout);
  }
  std::cout.flush();
  if (!options.plot.empty()) plot_comparison(report, runs, options.plot);
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CompareOptions>();
  // TRAC-IK's protocol: restarts fill the 5 ms budget, which binds long before this count does.
  options->solver.time_budget_ms = 5.0;
  options->solver.max_restarts = 1000;
  CLI::App* command = app.add_subcommand(
      "compare", "run the same targets through several backends and compare success and speed");
  options->robot.add_to(*command);
  command
      ->add_option("--targets", options->targets,
                   "a count N of random reachable targets FK(q), q uniform within limits; or a "
                   "targets file")
      ->capture_default_str();
  CLI::Option* backends = command->add_option(
      "--backends", options->backends,
      "comma-separated backends or chains a+b (default: " + default_solver_chain() +
          ", every native backend, nlopt-lbfgs, ceres-lm and kdl-nr-jl when "
          "built; kdl-lma instead of kdl-nr-jl for position, orientation and "
          "weighted goals, neither for axis and bounded goals; no coordinate "
          "descent for bounded and weighted goals)");
  command
      ->add_option("--goal", options->goal,
                   "the goal of the random targets, from FK(q): pose, position, orientation, "
                   "axis (position and the --axis tool axis along its direction at q), bounded "
                   "(--bounds) or weighted (--weights)")
      ->check(CLI::IsMember(goal_kind_names()))
      ->capture_default_str();
  command->add_option("--axis", options->axis,
                      "with --goal axis: the tool-frame unit axis \"ax ay az\" (default 0 0 1)");
  options->log_goal.add_to(*command);
  command->add_option("--start", options->start, "initial guesses: nominal (mid-limits) or random")
      ->check(CLI::IsMember({"nominal", "random"}))
      ->capture_default_str();
  command
      ->add_option("--tolerance", options->tolerance,
                   "standard (1e-5, 1e-5 m) or strict (1e-9, 1e-9 L); --tol-rot (or "
                   "--tol-angle)/--tol-pos override")
      ->check(CLI::IsMember({"standard", "strict"}))
      ->capture_default_str();
  command->add_option("--format", options->format, "table, markdown, csv or json")
      ->check(CLI::IsMember({"table", "markdown", "csv", "json"}))
      ->capture_default_str();
  command->add_option("--plot", options->plot,
                      "also draw success rates and time distributions to this .svg or .png");
  command->add_flag("--orthonormalize", options->orthonormalize,
                    "project a targets file's rotations onto SO(3) instead of rejecting them");
  options->solver.add_to(*command, "seed of the targets, the random starts and the restarts");
  command->footer(
      "Defaults: --time-budget-ms 5, --max-restarts 1000 (the budget binds first). Success is "
      "decided by screwik's FK of the returned q and the joint limits.");
  command->callback([options, backends, &exit_code] {
    options->backends_given = backends->count() > 0;
    exit_code = run_compare(*options);
  });
}

}  // namespace screwik::cli
