// The experiment of `screwik compare` (../shared/BENCHMARK.md): the same targets from the same
// seeds for every backend or chain, in one run. Success is decided here, by screwik's FK of the
// returned Θ against the tolerances and by the joint limits, never by a backend's claim.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "progress_bar.hpp"
#include "screwik/robot.hpp"
#include "screwik/solver.hpp"
#include "target_file.hpp"

namespace screwik::cli {

// The success tolerances, on the eq-77 errors:
//   standard: Err_R ≤ 1e-5 and Err_P ≤ 1e-5 m, converted to the model's length unit
//             (0.01 mm in a mm model), TRAC-IK's published protocol;
//   strict:   Err_R ≤ 1e-9 and Err_P ≤ 1e-9·L (L: the model's length scale).
struct ComparisonTolerance {
  std::string name;  // "standard", "strict" or "custom" when --tol-rot/--tol-pos override
  double rot = 0.0;
  double pos = 0.0;
  std::string unit;  // the model's length unit
};

// Throws InputError for an unknown preset, or for "standard" on a model whose length unit is not
// known (then --tol-pos must be given).
ComparisonTolerance comparison_tolerance(const std::string& preset, const Robot& robot,
                                         std::optional<double> tol_rot,
                                         std::optional<double> tol_pos);

struct TargetOutcome {
  bool success = false;
  double time_us = 0.0;  // wall-clock time of Solver::solve
  int iterations = 0;
  int restarts = 0;  // restarts the Solver made for this target
  // "" on success, else the status ("iteration_limit", …) or "rejected_by_fk" when the solver
  // reported convergence that screwik's FK or the limits do not confirm.
  std::string failure;
};

struct BackendRun {
  std::string name;  // a backend or a chain "a+b"
  std::vector<TargetOutcome> outcomes;
};

// Runs every target (each with its seed) through every solver, interleaved target by target so
// that the machine's slow spells fall on every backend alike. One Solver::Workspace per solver,
// reused across targets.
std::vector<BackendRun> run_comparison(const Robot& robot, const std::vector<Target>& targets,
                                       const std::vector<Solver>& solvers,
                                       const SolverOptions& options,
                                       const ComparisonTolerance& tolerance, ProgressBar& progress);

struct TimeStatistics {
  double mean = 0.0, median = 0.0, p95 = 0.0, max = 0.0;
};

struct BackendSummary {
  std::string name;
  int targets = 0;
  int successes = 0;
  double success_rate = 0.0;
  TimeStatistics time_us;  // over every target, failures included
  double mean_iterations = 0.0;
  double mean_restarts = 0.0;
  std::map<std::string, int> failures;
};

BackendSummary summarize(const BackendRun& run);

// Mean, median, 95th percentile (nearest rank) and maximum of `values` (not empty).
TimeStatistics time_statistics(std::vector<double> values);

}  // namespace screwik::cli
