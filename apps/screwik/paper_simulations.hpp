// The experiments of the paper's Section 4, as data: traced single solves (Simulations I, II, V)
// and success rates over random targets (Simulation III). Simulation IV is
// screwik/trajectory.hpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "paper_tables.hpp"
#include "screwik/backend.hpp"

namespace screwik::cli {

// One backend from one initial guess of a paper case, with its per-iteration trace.
struct TracedSolve {
  std::string robot, start, backend;
  SolveResult result;
};

// Every (case, initial guess, backend) with the trace recorded; the target is FK(Θ_goal).
std::vector<TracedSolve> traced_solves(const std::vector<PaperCase>& cases,
                                       const std::vector<std::string>& backends,
                                       const RunOptions& options);

// Columns robot,start,backend,iteration,time_us,f,err_rot,err_pos,step.
void write_traces_csv(const std::vector<TracedSolve>& solves, const std::string& path);

struct SuccessRate {
  std::string robot, backend;
  int targets = 0, successes = 0;
  double mean_time_us = 0.0, median_time_us = 0.0;
};

// Simulation III: `targets` random goals FK(Θ_goal) and as many random initial guesses, both
// drawn within the limits from `random_seed`, solved by every backend without restarts;
// success Err_R ≤ 1e-6 and Err_P ≤ 1e-6 mm (converted to the model's unit), decided by
// screwik's FK, within `max_iterations`. A progress bar per robot on a terminal.
std::vector<SuccessRate> success_rates(const std::vector<std::string>& robots,
                                       const std::vector<std::string>& backends, int targets,
                                       std::uint64_t random_seed, int max_iterations);

// Columns robot,backend,targets,successes,success_rate,mean_time_us,median_time_us.
void write_success_csv(const std::vector<SuccessRate>& rates, const std::string& path);

}  // namespace screwik::cli
