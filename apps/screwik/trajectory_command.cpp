// `screwik trajectory`: inverse kinematics along a path of poses (the built-in letter F of the
// paper's Simulation IV, or a CSV file) with warm starts, written as joint positions, velocities
// and accelerations.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "letter_f_path.hpp"
#include "number_list.hpp"
#include "posture_flags.hpp"
#include "python_plot.hpp"
#include "robot_option.hpp"
#include "screwik/backends.hpp"
#include "screwik/error.hpp"
#include "screwik/length_unit.hpp"
#include "screwik/output_file.hpp"
#include "solver_flags.hpp"
#include "trajectory_csv.hpp"

namespace screwik::cli {
namespace {

// The paper's mean time per trajectory point (Simulation IV, MATLAB).
constexpr double kPaperMillisecondsPerPoint = 5.7;

struct TrajectoryOptions {
  RobotOption robot;
  std::string shape = "letter-f";
  std::string poses;
  std::string seed;
  std::string backend = default_solver_chain();
  double rate_hz = 100.0;
  double duration_s = 20.0;
  TrackingOptions tracking;
  std::string out = ".";
  bool plot = false;
  SolverFlags solver;
  PostureFlags posture;
};

double millimetres_to_model(const Robot& robot) {
  const std::optional<double> metres = metres_per_unit(robot.length_unit());
  if (!metres) {
    throw InputError("--shape letter-f is defined in mm and the model's length unit '" +
                     robot.length_unit() + "' is not known; give the path with --poses");
  }
  return 1e-3 / *metres;
}

// The rule of a TrackingOptions field, for its flag.
template <class Field, class Set>
CLI::Validator tracking_rule(Set set) {
  return options_rule<TrackingOptions, Field>(set);
}

int run_trajectory(const TrajectoryOptions& options) {
  const Robot robot = options.robot.load();
  const std::vector<TimedPose> path =
      options.poses.empty()
          ? letter_f_path(options.rate_hz, options.duration_s, millimetres_to_model(robot))
          : read_pose_path_csv(options.poses);
  SolverOptions solver_options = options.solver.options(SolverOptions{}.tol_rot, std::nullopt);
  solver_options.posture = options.posture.options(robot);
  const Solver solver =
      make_checked_solver(options.backend, robot, options.solver.backend_settings());
  const Eigen::VectorXd seed = options.seed.empty()
                                   ? robot.nominal_configuration()
                                   : parse_joint_values(options.seed, robot, "--seed");
  const Trajectory trajectory =
      solve_trajectory(robot, path, solver, solver_options, seed, options.tracking);

  const std::filesystem::path directory = options.out;
  std::filesystem::create_directories(directory);
  const std::filesystem::path csv = directory / "trajectory.csv";
  {
    OutputFile out(csv);
    write_trajectory_csv(robot, trajectory, out.stream());
    out.commit();
  }
  for (std::size_t i = 0; i < trajectory.points.size(); ++i) {
    const TrajectoryPoint& point = trajectory.points[i];
    if (point.branch_change) {
      std::fprintf(stderr,
                   "screwik: branch change at point %zu, t = %.3f s (a joint moved > %g rad from "
                   "the last converged point; found by %s)\n",
                   i, point.target.t, options.tracking.jump_rad, to_string(point.phase));
    } else if (point.jump) {
      std::fprintf(stderr,
                   "screwik: branch jump at point %zu, t = %.3f s (a joint moved > %g rad)\n", i,
                   point.target.t, options.tracking.jump_rad);
    }
  }
  const std::size_t count = trajectory.points.size();
  std::printf("%s, solver %s: %zu points, %d converged, %d branch jumps, %zu branch changes\n",
              robot.name().c_str(), solver.name().c_str(), count, trajectory.converged,
              trajectory.jumps, trajectory.branch_changes.size());
  std::printf(
      "time per point: mean %.1f us, median %.1f us (paper, MATLAB: %.1f ms, %.0fx the mean)\n",
      trajectory.mean_solve_us, trajectory.median_solve_us, kPaperMillisecondsPerPoint,
      kPaperMillisecondsPerPoint * 1e3 / trajectory.mean_solve_us);
  std::printf("wrote %s\n", csv.string().c_str());
  if (options.plot) {
    run_plot_script("plot_trajectory.py", {csv.string(), (directory / "trajectory").string()});
    std::printf("wrote %s/trajectory_path.{svg,png} and trajectory_joints.{svg,png}\n",
                directory.string().c_str());
  }
  return 0;
}

}  // namespace

void add_trajectory_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<TrajectoryOptions>();
  CLI::App* command = app.add_subcommand(
      "trajectory", "inverse kinematics along a path of poses with warm starts (Simulation IV)");
  options->robot.add_to(*command);
  CLI::Option* shape =
      command
          ->add_option("--shape", options->shape,
                       "built-in path: letter-f (200 x 120 mm in the plane x = 400 mm of the UR5 "
                       "base, tool R = diag(-1, 1, -1))")
          ->check(CLI::IsMember({"letter-f"}))
          ->capture_default_str();
  command->add_option("--poses", options->poses, "CSV path t,x,y,z,qw,qx,qy,qz (header line)")
      ->excludes(shape);
  command->add_option("--seed", options->seed,
                      "initial guess of the first point \"q1 ... qn\" (default: nominal)");
  command
      ->add_option("--backend", options->backend,
                   "a backend or a fallback chain a+b+c (see `screwik backends`)")
      ->capture_default_str();
  command->add_option("--rate-hz", options->rate_hz, "sample rate of the built-in shape")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--duration-s", options->duration_s, "duration of the built-in shape")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      ->add_option("--jump-rad", options->tracking.jump_rad,
                   "a joint step above this (rad; prismatic: this x L / 2pi) is a branch jump")
      ->check(tracking_rule<double>([](TrackingOptions& o, double v) { o.jump_rad = v; }))
      ->capture_default_str();
  command
      ->add_option("--near-restarts", options->tracking.near_restarts,
                   "after a failed warm start, restarts from seeds drawn near the previous "
                   "solution, before the random ones (--max-restarts)")
      ->check(tracking_rule<int>([](TrackingOptions& o, int v) { o.near_restarts = v; }))
      ->capture_default_str();
  command
      ->add_option("--near-radius-rad", options->tracking.near_radius_rad,
                   "the largest offset of those seeds from the previous solution (rad; prismatic: "
                   "this x L / 2pi)")
      ->check(tracking_rule<double>([](TrackingOptions& o, double v) { o.near_radius_rad = v; }))
      ->capture_default_str();
  command
      ->add_option("--point-budget-ms", options->tracking.point_budget_ms,
                   "budget of each point, all its attempts together, ms (default: "
                   "--time-budget-ms)")
      ->check(tracking_rule<double>([](TrackingOptions& o, double v) { o.point_budget_ms = v; }));
  command
      ->add_option("--path-budget-ms", options->tracking.path_budget_ms,
                   "budget of the whole path, ms; a point reached after it is time_limit "
                   "(default: none)")
      ->check(tracking_rule<double>([](TrackingOptions& o, double v) { o.path_budget_ms = v; }));
  command->add_option("--out", options->out, "directory for trajectory.csv (and the plots)")
      ->capture_default_str();
  command->add_flag("--plot", options->plot,
                    "draw the path (desired vs achieved) and the joints against time, SVG and PNG");
  // Random restarts come only after the warm start and the near restarts fail, and choose the
  // solution closest to the previous point (screwik/trajectory.hpp).
  options->solver.add_to(*command, "seed of the near and random restarts' generator");
  options->posture.add_to(*command);
  command->callback([options, &exit_code] { exit_code = run_trajectory(*options); });
}

}  // namespace screwik::cli
