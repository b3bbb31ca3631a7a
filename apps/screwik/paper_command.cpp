// `screwik paper`: the paper's five simulations (Section 4) as CSV data, figures
// (apps/plots/plot_paper.py) and a Markdown report that puts our numbers beside the paper's.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "commands.hpp"
#include "letter_f_path.hpp"
#include "machine_description.hpp"
#include "paper_simulations.hpp"
#include "python_plot.hpp"
#include "screwik/backends.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/output_file.hpp"
#include "screwik/registry.hpp"
#include "solver_flags.hpp"
#include "trajectory_csv.hpp"

namespace screwik::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kNativeBackends[] = {"nr", "ccd", "iccd", "niccd"};
// Simulation III's robots and the paper's NICCD success rates for them (Section 4.3, Figure 4).
const std::vector<std::string> kSimulation3Robots = {"3p", "3r", "scara", "ur5", "wam7r"};
const std::map<std::string, double> kPaperNiccdRate = {
    {"3p", 100.0}, {"3r", 100.0}, {"scara", 100.0}, {"ur5", 94.5}, {"wam7r", 93.1}};

struct PaperOptions {
  std::string out;
  int targets_per_robot = 500;
  std::uint64_t random_seed = 1;
  bool plots = true;
};

// The native backends first (the paper's methods), then every other registered one.
std::vector<std::string> every_backend() {
  std::vector<std::string> names;
  const BackendRegistry& registry = BackendRegistry::global();
  for (const char* name : kNativeBackends) {
    if (registry.contains(name)) names.emplace_back(name);
  }
  for (const BackendInfo& info : registry.list()) {
    if (std::find(names.begin(), names.end(), info.name) == names.end()) names.push_back(info.name);
  }
  return names;
}

void require_backends(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    if (!BackendRegistry::global().contains(name)) {
      throw InputError("screwik paper needs the native backend '" + name +
                       "' (backends/native), which this build does not have");
    }
  }
}

// The iteration at which a trace first meets both tolerances, or -1.
int first_converged_iteration(const SolveResult& result, double tol_rot, double tol_pos) {
  for (const TraceEntry& entry : result.trace) {
    if (entry.err_rot <= tol_rot && entry.err_pos <= tol_pos) return entry.iteration;
  }
  return -1;
}

const TracedSolve& find_solve(const std::vector<TracedSolve>& solves, const std::string& robot,
                              const std::string& start, const std::string& backend) {
  for (const TracedSolve& solve : solves) {
    if (solve.robot == robot && solve.start == start && solve.backend == backend) return solve;
  }
  throw std::logic_error("paper: no solve for " + robot + " " + start + " " + backend);
}

void write_solve_table(const std::vector<TracedSolve>& solves, std::ostream& md) {
  md << "| robot | start | backend | status | iterations | Err_R | Err_P (mm) | time (µs) |\n"
        "|---|---|---|---|---|---|---|---|\n";
  char line[256];
  for (const TracedSolve& s : solves) {
    std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %d | %.3g | %.3g | %.0f |\n",
                  s.robot.c_str(), s.start.c_str(), s.backend.c_str(), to_string(s.result.status),
                  s.result.iterations, s.result.err_rot, s.result.err_pos, s.result.elapsed_us);
    md << line;
  }
}

int run_paper(const PaperOptions& options) {
  if (options.targets_per_robot < 1) throw InputError("--targets-per-robot must be at least 1");
  require_backends({"nr", "ccd", "iccd", "niccd"});
  const fs::path directory = options.out;
  fs::create_directories(directory);
  auto file = [&](const char* name) { return (directory / name).string(); };

  // Simulation I: SCARA and UR5 from Θ_in1 and Θ_in2, NICCD against NR (Figure 2); tol_pos
  // unset: 1e-9·L of each robot.
  RunOptions sim1;
  sim1.tol_rot = 1e-9;
  sim1.max_iterations = 100;
  const std::vector<TracedSolve> simulation1 = traced_solves(table_3(), {"niccd", "nr"}, sim1);
  write_traces_csv(simulation1, file("sim1_traces.csv"));

  // Simulation II: Stanford Arm and WAM7R from Θ_in, 150 iterations with the convergence test
  // off (tolerances 0), NICCD against NR (Figure 3).
  RunOptions sim2;
  sim2.tol_rot = 0.0;
  sim2.tol_pos = 0.0;
  sim2.max_iterations = 150;
  const std::vector<TracedSolve> simulation2 = traced_solves(table_4(), {"niccd", "nr"}, sim2);
  write_traces_csv(simulation2, file("sim2_traces.csv"));

  // Simulation III: success rates over random goals and initial guesses (Figure 4), without
  // restarts.
  const int sim3_iterations = 100;
  const std::vector<std::string> backends = every_backend();
  const std::vector<SuccessRate> simulation3 =
      success_rates(kSimulation3Robots, backends, options.targets_per_robot, options.random_seed,
                    sim3_iterations);
  write_success_csv(simulation3, file("sim3_success.csv"));

  // Simulation IV: the letter F on the UR5 with warm starts (Figures 5 and 6), no restarts, near
  // or random: each point from the previous solution alone. tol_pos unset: 1e-9·L.
  SolverOptions sim4;
  sim4.tol_rot = 1e-9;
  sim4.max_iterations = 100;
  sim4.max_restarts = 0;
  const Robot ur5 = builtin_robot("ur5");
  const Solver niccd = make_solver("niccd");
  const Trajectory simulation4 =
      solve_trajectory(ur5, letter_f_path(100.0, 20.0, 1.0), niccd, sim4,
                       ur5.nominal_configuration(), TrackingOptions{.near_restarts = 0});
  {
    OutputFile out(file("sim4_trajectory.csv"));
    write_trajectory_csv(ur5, simulation4, out.stream());
    out.commit();
  }

  // Simulation V: UR5 from Θ_in2, CCD, ICCD and NICCD (Figures 7–9), to the Simulation III
  // tolerances (the paper does not state Simulation V's).
  RunOptions sim5;
  sim5.tol_rot = 1e-6;
  sim5.tol_pos = 1e-6;
  sim5.max_iterations = 200;
  const PaperCase& ur5_row = ur5_case();
  const PaperCase ur5_in2{ur5_row.robot, ur5_row.theta_goal, {ur5_row.theta_in[1]}};
  const std::vector<TracedSolve> simulation5 =
      traced_solves({ur5_in2}, {"ccd", "iccd", "niccd"}, sim5);
  write_traces_csv(simulation5, file("sim5_traces.csv"));

  OutputFile report(file("report.md"));
  std::ostream& md = report.stream();
  char line[512];
  md << "# screwik: the NICCD paper's Section 4, reproduced\n\n"
     << "Machine: " << machine_description() << " (" << build_type() << " build). "
     << "Targets are FK(Θ_goal) computed by screwik from the paper's Tables 3–4.\n\n";

  md << "## Simulation I (Figure 2): SCARA and UR5, NICCD and NR\n\n"
        "Tolerances Err_R ≤ 1e-9, Err_P ≤ 1e-9·L, at most 100 iterations. Paper: NICCD converges "
        "from both Θ_in1 and Θ_in2; NR converges from Θ_in1 and diverges from Θ_in2.\n\n";
  write_solve_table(simulation1, md);
  md << "\nData: sim1_traces.csv; figures sim1_iterations, sim1_time.\n\n";

  md << "## Simulation II (Figure 3): Stanford Arm and WAM7R, 150 iterations, tolerances 0\n\n"
        "Paper: NICCD reaches Err_P ≈ 1e-13 mm and Err_R ≈ 1e-15; NR's Err_R stays near 1e-11.\n\n";
  write_solve_table(simulation2, md);
  md << "\nErrors after the 150th iteration. Data: sim2_traces.csv; figure sim2_iterations.\n\n";

  md << "## Simulation III (Figure 4): success rate (%)\n\n";
  std::snprintf(line, sizeof line,
                "%d random goals FK(Θ_goal) and %d random initial guesses per robot (random seed "
                "%llu), success Err_R ≤ 1e-6 and Err_P ≤ 1e-6 mm by screwik's FK, %d iterations, "
                "no restarts.\n\n",
                options.targets_per_robot, options.targets_per_robot,
                static_cast<unsigned long long>(options.random_seed), sim3_iterations);
  md << line << "| robot | paper NICCD |";
  for (const std::string& backend : backends) md << ' ' << backend << " |";
  md << "\n|---|---|";
  for (std::size_t b = 0; b < backends.size(); ++b) md << "---|";
  md << '\n';
  for (const std::string& robot : kSimulation3Robots) {
    std::snprintf(line, sizeof line, "| %s | ≈ %.1f |", robot.c_str(), kPaperNiccdRate.at(robot));
    md << line;
    for (const SuccessRate& rate : simulation3) {
      if (rate.robot != robot) continue;
      std::snprintf(line, sizeof line, " %.1f |", 100.0 * rate.successes / rate.targets);
      md << line;
    }
    md << '\n';
  }
  md << "\nData: sim3_success.csv (also mean and median solve times); figure sim3_success.\n\n";

  md << "## Simulation IV (Figures 5–6): the letter F on the UR5\n\n"
        "Our definition (the paper gives none in numbers): 200 mm tall, 120 mm wide, in the plane "
        "x = 400 mm of the UR5 base frame; corners (mm) (400, −60, 100) → (400, −60, 300) → "
        "(400, 60, 300) → (400, −60, 200) → (400, 30, 200), the third segment being the pen-up "
        "move; quintic timing per segment, 20 s at 100 Hz; tool orientation diag(−1, 1, −1). "
        "NICCD, each solution seeding the next, the first from the nominal configuration";
  std::snprintf(line, sizeof line,
                "; each point to Err_R ≤ 1e-9, Err_P ≤ 1e-9·L, at most %d iterations, %d restarts, "
                "no time budget.\n\n",
                sim4.max_iterations, sim4.max_restarts);
  md << line;
  std::snprintf(line, sizeof line,
                "| | ours | paper |\n|---|---|---|\n| points | %zu | — |\n| converged | %d | — |\n"
                "| branch jumps | %d | — |\n| mean time per point | %.1f µs | 5.7 ms (MATLAB) |\n"
                "| median time per point | %.1f µs | — |\n",
                simulation4.points.size(), simulation4.converged, simulation4.jumps,
                simulation4.mean_solve_us, simulation4.median_solve_us);
  md << line << "\nData: sim4_trajectory.csv; figures sim4_path, sim4_joints.\n\n";

  md << "## Simulation V (Figures 7–9): UR5 from Θ_in2, CCD, ICCD and NICCD\n\n"
        "Tolerances Err_R ≤ 1e-6, Err_P ≤ 1e-6 mm, at most 200 iterations.\n\n";
  const SolveResult& iccd = find_solve(simulation5, "ur5", "in2", "iccd").result;
  const SolveResult& ccd = find_solve(simulation5, "ur5", "in2", "ccd").result;
  const SolveResult& niccd_v = find_solve(simulation5, "ur5", "in2", "niccd").result;
  const double iccd_after_2 = iccd.trace.size() > 2 ? iccd.trace[2].err_pos : iccd.err_pos;
  std::string steps;
  for (const TraceEntry& entry : niccd_v.trace) {
    if (entry.iteration == 0) continue;
    steps += (steps.empty() ? "" : ", ") + std::string(to_string(entry.step));
  }
  std::snprintf(line, sizeof line,
                "| | ours | paper |\n|---|---|---|\n| ICCD Err_P after 2 iterations | %.4f mm | "
                "5.8159 mm |\n| CCD iterations to converge | %d | 29 |\n| ICCD iterations to "
                "converge | %d | — |\n| NICCD iterations to converge | %d | 4 |\n",
                iccd_after_2, first_converged_iteration(ccd, sim5.tol_rot, *sim5.tol_pos),
                first_converged_iteration(iccd, sim5.tol_rot, *sim5.tol_pos),
                first_converged_iteration(niccd_v, sim5.tol_rot, *sim5.tol_pos));
  md << line << "| NICCD steps | " << steps << " | iccd, iccd, newton, newton |\n"
     << "\n(−1: not converged within the iteration limit.) Data: sim5_traces.csv; figures "
        "sim5_iterations, sim5_time, sim5_steps.\n";
  report.commit();

  std::printf(
      "wrote %s/{sim1_traces,sim2_traces,sim3_success,sim4_trajectory,sim5_traces}.csv "
      "and report.md\n",
      directory.string().c_str());
  std::printf(
      "protocol: single backend runs in Simulations I (%d iterations), II (%d iterations, "
      "tolerances 0) and V (%d iterations); III %d iterations, no restarts; IV warm starts, %d "
      "iterations and %d restarts per point; no time budget; tolerances in report.md\n",
      sim1.max_iterations, sim2.max_iterations, sim5.max_iterations, sim3_iterations,
      sim4.max_iterations, sim4.max_restarts);
  if (options.plots) {
    run_plot_script("plot_paper.py", {directory.string()});
    std::printf("wrote the figures (SVG and PNG) into %s\n", directory.string().c_str());
  }
  return 0;
}

}  // namespace

void add_paper_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PaperOptions>();
  CLI::App* command = app.add_subcommand(
      "paper", "reproduce the NICCD paper's Section 4: data, figures and a report");
  command->add_option("--out", options->out, "directory for the CSVs, figures and report.md")
      ->required();
  command
      ->add_option("--targets-per-robot", options->targets_per_robot,
                   "Simulation III: random targets (and initial guesses) per robot")
      ->capture_default_str();
  command->add_option("--random-seed", options->random_seed, "Simulation III's random stream")
      ->check(unsigned_integer())
      ->capture_default_str();
  command->add_flag("!--no-plots", options->plots,
                    "write only the data and the report (no matplotlib figures)");
  command->callback([options, &exit_code] { exit_code = run_paper(*options); });
}

}  // namespace screwik::cli
