// Batch throughput (solve_batch, batch.hpp): 1,000 random reachable UR5 targets from the nominal
// seed with the Solver's defaults (lm, restarts), on 1 and 2 threads. Wall-clock time, reported as
// solves per second (items_per_second); the scaling is the ratio of the two, measured in the same
// run.
#include <benchmark/benchmark.h>

#include <vector>

#include "screwik/backends.hpp"
#include "screwik/batch.hpp"
#include "screwik/model_file.hpp"
#include "screwik/random_targets.hpp"

namespace screwik {
namespace {

void BatchThroughput(benchmark::State& state) {
  const Robot robot = builtin_robot("ur5");
  const std::vector<Target> targets = random_targets(robot, 1000, 1, InitialGuess::kNominal);
  register_builtin_backends();
  const Solver solver = make_solver("lm");
  BatchSolver batch(solver, robot, static_cast<int>(state.range(0)));
  const SolverOptions options;
  std::vector<SolveResult> results;
  batch.solve(targets, options, results);  // warm-up
  double converged = 0;
  for (auto _ : state) {
    batch.solve(targets, options, results);
    for (const SolveResult& result : results) converged += result.converged();
  }
  const double solves = static_cast<double>(state.iterations() * targets.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(solves));
  state.counters["success"] = benchmark::Counter(converged / solves);
}

BENCHMARK(BatchThroughput)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace screwik
