#include "paper_simulations.hpp"

#include "progress_bar.hpp"
#include "screwik/backends.hpp"
#include "screwik/comparison.hpp"
#include "screwik/length_unit.hpp"
#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/output_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/random_targets.hpp"

namespace screwik::cli {
std::vector<TracedSolve> traced_solves(const std::vector<PaperCase>& cases,
                                       const std::vector<std::string>& backends,
                                       const RunOptions& options) {
  RunOptions traced = options;
  traced.record_trace = true;
  std::vector<TracedSolve> solves;
  for (const PaperCase& paper_case : cases) {
    const Robot robot = builtin_robot(paper_case.robot);
    const Objective objective(robot, forward_kinematics(robot, paper_case.theta_goal));
    for (const auto& [start, theta_in] : paper_case.theta_in) {
      for (const std::string& name : backends) {
        const std::unique_ptr<Backend> backend = make_backend(name);
        solves.push_back(
            {paper_case.robot, start, name, backend->solve(objective, theta_in, traced)});
      }
    }
  }
  return solves;
}

void write_traces_csv(const std::vector<TracedSolve>& solves, const std::string& path) {
  OutputFile file(path);
  std::ostream& out = file.stream();
  out.precision(17);
  out << "robot,start,backend,iteration,time_us,f,err_rot,err_pos,step\n";
  for (const TracedSolve& solve : solves) {
    for (const TraceEntry& entry : solve.result.trace) {
      out << solve.robot << ',' << solve.start << ',' << solve.backend << ',' << entry.iteration
          << ',' << entry.elapsed_us << ',' << entry.f << ',' << entry.err_rot << ','
          << entry.err_pos << ',' << to_string(entry.step) << '\n';
    }
  }
  file.commit();
}

std::vector<SuccessRate> success_rates(const std::vector<std::string>& robots,
                                       const std::vector<std::string>& backends, int targets,
                                       std::uint64_t random_seed, int max_iterations) {
  std::vector<SuccessRate> rates;
  for (const std::string& name : robots) {
    const Robot robot = builtin_robot(name);
    const std::optional<double> metres = metres_per_unit(robot.length_unit());
    const double millimetre = metres ? 1e-3 / *metres : 1.0;
    const PoseTolerance tolerance{1e-6, 1e-6 * millimetre};
    SolverOptions options;
    options.tol_rot = tolerance.rot;
    options.tol_pos = tolerance.pos;
    options.max_iterations = max_iterations;
    options.max_restarts = 0;
    options.random_seed = restart_seed(random_seed);
    std::vector<Solver> solvers;
    for (const std::string& backend : backends) solvers.push_back(make_solver(backend));
    const std::vector<Target> goals =
        random_targets(robot, targets, random_seed, InitialGuess::kRandom);
    std::vector<BackendRun> runs;
    {
      ProgressBar progress(targets, "paper: Simulation III, " + name);
      runs = run_comparison(
          robot, goals, solvers, options, tolerance,
          [&](std::size_t done, std::size_t) { progress.update(static_cast<int>(done)); });
    }
    for (const BackendRun& run : runs) {
      const BackendSummary summary = summarize(run);
      rates.push_back({name, run.name, summary.targets, summary.successes, summary.time_us.mean,
                       summary.time_us.median});
    }
  }
  return rates;
}

void write_success_csv(const std::vector<SuccessRate>& rates, const std::string& path) {
  OutputFile file(path);
  std::ostream& out = file.stream();
  out.precision(17);
  out << "robot,backend,targets,successes,success_rate,mean_time_us,median_time_us\n";
  for (const SuccessRate& rate : rates) {
    out << rate.robot << ',' << rate.backend << ',' << rate.targets << ',' << rate.successes << ','
        << static_cast<double>(rate.successes) / rate.targets << ',' << rate.mean_time_us << ','
        << rate.median_time_us << '\n';
  }
  file.commit();
}

}  // namespace screwik::cli
