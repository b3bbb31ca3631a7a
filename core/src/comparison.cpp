#include "screwik/comparison.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <memory>
#include <numeric>

#include "screwik/error.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/objective.hpp"
#include "screwik/workspace.hpp"

namespace screwik {
namespace {

// The calling thread's CPU time (POSIX), to tell computation from time the thread was not running.
double thread_cpu_time_us() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return 1e6 * static_cast<double>(now.tv_sec) + 1e-3 * static_cast<double>(now.tv_nsec);
}

// The calling thread's involuntary context switches plus page faults so far (Linux's
// RUSAGE_THREAD): what the machine, not the code, adds to a solve's CPU time.
long thread_disturbances() {
  rusage usage{};
  getrusage(RUSAGE_THREAD, &usage);
  return usage.ru_nivcsw + usage.ru_minflt + usage.ru_majflt;
}

}  // namespace

std::vector<BackendRun> run_comparison(const Robot& robot, const std::vector<Target>& targets,
                                       const std::vector<Solver>& solvers,
                                       const SolverOptions& options, const PoseTolerance& tolerance,
                                       const ComparisonProgress& progress) {
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (!targets[t].seed) {
      throw InputError("run_comparison: target " + std::to_string(t + 1) + " has no seed");
    }
  }
  using Clock = std::chrono::steady_clock;
  std::vector<BackendRun> runs(solvers.size());
  std::vector<std::unique_ptr<Solver::Workspace>> workspaces;
  for (std::size_t b = 0; b < solvers.size(); ++b) {
    runs[b].name = solvers[b].name();
    runs[b].outcomes.resize(targets.size());
    workspaces.push_back(solvers[b].make_workspace(robot));
  }
  Workspace check(robot);
  SolveResult result;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const Goal goal = targets[t].goal_to_reach();
    const Objective objective(robot, goal);
    for (std::size_t b = 0; b < solvers.size(); ++b) {
      const long disturbances_start = thread_disturbances();
      const double cpu_start = thread_cpu_time_us();
      const Clock::time_point start = Clock::now();
      solvers[b].solve(objective, *targets[t].seed, options, *workspaces[b], result);
      const Clock::time_point end = Clock::now();
      const double cpu_end = thread_cpu_time_us();
      const long disturbances_end = thread_disturbances();

      TargetOutcome& outcome = runs[b].outcomes[t];
      outcome.time_us = std::chrono::duration<double, std::micro>(end - start).count();
      outcome.cpu_time_us = cpu_end - cpu_start;
      outcome.disturbed = disturbances_end != disturbances_start;
      outcome.iterations = result.iterations;
      outcome.restarts = result.restarts;
      outcome.success = verify(robot, goal, result.q, tolerance, check).reached();
      outcome.distance_to_seed = outcome.success
                                     ? configuration_distance(robot, result.q, *targets[t].seed)
                                     : std::numeric_limits<double>::quiet_NaN();
      if (!outcome.success) {
        outcome.failure = result.converged() ? "rejected_by_fk" : to_string(result.status);
      }
    }
    if (progress) progress(t + 1, targets.size());
  }
  return runs;
}

TimeStatistics time_statistics(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  TimeStatistics stats;
  stats.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(n);
  stats.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  const auto percentile = [&](double p) {
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(n)));
    return values[std::max<std::size_t>(rank, 1) - 1];
  };
  stats.p95 = percentile(0.95);
  stats.p999 = percentile(0.999);
  stats.max = values.back();
  return stats;
}

BackendSummary summarize(const BackendRun& run) {
  BackendSummary summary;
  summary.name = run.name;
  summary.targets = static_cast<int>(run.outcomes.size());
  std::vector<double> times, cpu_times, undisturbed_cpu_times;
  double iterations = 0.0, restarts = 0.0, distance = 0.0;
  for (const TargetOutcome& outcome : run.outcomes) {
    times.push_back(outcome.time_us);
    cpu_times.push_back(outcome.cpu_time_us);
    if (outcome.disturbed) {
      ++summary.disturbed;
    } else {
      undisturbed_cpu_times.push_back(outcome.cpu_time_us);
    }
    iterations += outcome.iterations;
    restarts += outcome.restarts;
    if (outcome.success) {
      ++summary.successes;
      distance += outcome.distance_to_seed;
    } else {
      ++summary.failures[outcome.failure];
    }
  }
  const double n = static_cast<double>(summary.targets);
  summary.success_rate = summary.successes / n;
  summary.time_us = time_statistics(std::move(times));
  summary.cpu_time_us = time_statistics(std::move(cpu_times));
  if (!undisturbed_cpu_times.empty()) {
    summary.undisturbed_cpu_time_us = time_statistics(std::move(undisturbed_cpu_times));
  }
  summary.mean_iterations = iterations / n;
  summary.mean_restarts = restarts / n;
  summary.mean_distance_to_seed = summary.successes > 0 ? distance / summary.successes
                                                        : std::numeric_limits<double>::quiet_NaN();
  return summary;
}

}  // namespace screwik
