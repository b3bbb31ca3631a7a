// Several solvers on the same targets from the same seeds, in one run, and their statistics (the
// benchmark protocol, docs/benchmark.md). Success is decided by verify() (verification.hpp):
// screwik's FK of the returned Θ against the tolerance and the joint limits, never by a solver's
// claim.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "screwik/robot.hpp"
#include "screwik/solver.hpp"
#include "screwik/target.hpp"
#include "screwik/verification.hpp"

namespace screwik {

struct TargetOutcome {
  bool success = false;
  double time_us = 0.0;      // wall-clock time of Solver::solve
  double cpu_time_us = 0.0;  // CPU time of the solving thread in Solver::solve
  // Whether the machine disturbed the solve: the thread was preempted (an involuntary context
  // switch) or took a page fault, either of which the backend does not control.
  bool disturbed = false;
  int iterations = 0;
  int restarts = 0;  // restarts the Solver made for this target
  // configuration_distance (joint_configuration.hpp) of the returned q to the seed; NaN on failure.
  double distance_to_seed = 0.0;
  // "" on success, else the status ("iteration_limit", …) or "rejected_by_fk" when the solver
  // reported convergence that screwik's FK or the limits do not confirm.
  std::string failure;
};

struct BackendRun {
  std::string name;                     // the Solver's name: a backend or a chain "a+b"
  std::vector<TargetOutcome> outcomes;  // one per target, in the targets' order
};

// Called after each target has been through every solver, with the number done and the total.
using ComparisonProgress = std::function<void(std::size_t done, std::size_t total)>;

// Runs every target from its seed through every solver, interleaved target by target so that the
// machine's slow spells fall on every solver alike; one Solver::Workspace per solver, reused
// across targets. Throws InputError for a target without a seed (fill_missing_seeds,
// random_targets.hpp, gives them).
std::vector<BackendRun> run_comparison(const Robot& robot, const std::vector<Target>& targets,
                                       const std::vector<Solver>& solvers,
                                       const SolverOptions& options, const PoseTolerance& tolerance,
                                       const ComparisonProgress& progress = {});

struct TimeStatistics {
  double mean = 0.0, median = 0.0, p95 = 0.0, p999 = 0.0, max = 0.0;
};

struct BackendSummary {
  std::string name;
  int targets = 0;
  int successes = 0;
  double success_rate = 0.0;
  TimeStatistics time_us;      // over every target, failures included
  TimeStatistics cpu_time_us;  // the same for the solving thread's CPU time
  int disturbed = 0;           // solves the machine disturbed (TargetOutcome::disturbed)
  // The CPU time of the undisturbed solves (all zero when every solve was disturbed).
  TimeStatistics undisturbed_cpu_time_us;
  double mean_iterations = 0.0;
  double mean_restarts = 0.0;
  double mean_distance_to_seed = 0.0;   // over the successes (NaN without any)
  std::map<std::string, int> failures;  // failure → how many targets
};

// The statistics of one solver's run (of at least one target).
BackendSummary summarize(const BackendRun& run);

// Mean, median, 95th and 99.9th percentiles (nearest rank) and maximum of `values` (not empty).
TimeStatistics time_statistics(std::vector<double> values);

}  // namespace screwik
