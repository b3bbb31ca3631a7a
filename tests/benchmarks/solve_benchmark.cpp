// Whole solves on random reachable targets (standard tolerance of docs/benchmark.md:
// Err_R ≤ 1e-5, Err_P ≤ 0.01 mm): single native-backend runs from random seeds (100 iterations),
// and Solver chains with restarts on random mixed chains. The success rate is reported as a
// counter beside the time, since a fast failure is no success. Cross-backend comparisons on one
// robot with ratios against KDL: `screwik compare`.
#include <benchmark/benchmark.h>

#include <chrono>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "screwik/backends.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/solver.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

constexpr std::size_t kTargets = 256;  // a power of two: the index wraps with a mask

void Solve(benchmark::State& state, const std::string& backend_name,
           const std::string& robot_name) {
  const Robot robot = builtin_robot(robot_name);
  std::mt19937_64 rng(2024);
  std::vector<Objective> objectives;
  std::vector<Eigen::VectorXd> seeds;
  for (std::size_t k = 0; k < kTargets; ++k) {
    objectives.emplace_back(robot,
                            forward_kinematics(robot, test::random_configuration(robot, rng)));
    seeds.push_back(test::random_configuration(robot, rng));
  }
  register_builtin_backends();  // idempotent: nothing registers itself
  const auto backend = make_backend(backend_name);
  const auto ws = backend->make_workspace(robot);
  RunOptions options;
  options.tol_rot = 1e-5;
  options.tol_pos = 0.01;
  SolveResult result;
  std::size_t k = 0;
  double successes = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & (kTargets - 1);
    backend->solve(objectives[i], seeds[i], options, *ws, result);
    successes += result.converged();
  }
  state.counters["success"] = benchmark::Counter(successes / static_cast<double>(k));
}

BENCHMARK_CAPTURE(Solve, lm_ur5, "lm", "ur5");
BENCHMARK_CAPTURE(Solve, nr_ur5, "nr", "ur5");
BENCHMARK_CAPTURE(Solve, ccd_ur5, "ccd", "ur5");
BENCHMARK_CAPTURE(Solve, iccd_ur5, "iccd", "ur5");
BENCHMARK_CAPTURE(Solve, niccd_ur5, "niccd", "ur5");
BENCHMARK_CAPTURE(Solve, nr_wam7r, "nr", "wam7r");
BENCHMARK_CAPTURE(Solve, niccd_wam7r, "niccd", "wam7r");
BENCHMARK_CAPTURE(Solve, lm_wam7r, "lm", "wam7r");

// One random reachable target on each of kMixedChains random 5–8-joint chains mixing revolute and
// prismatic joints with limits, from the nominal seed, solved by a Solver chain on the protocol of
// docs/benchmark.md (standard tolerance, 5 ms budget, restarts until it binds): the README's "mixed
// chains". Each chain is solved once (the iteration count is fixed), so `success` is over
// kMixedChains distinct chains; the time is the solve alone (the per-robot workspace is made
// outside the clock) and includes failures, which take the whole budget.
constexpr int kMixedChains = 1000;

struct MixedChainProblem {
  Robot robot;
  Eigen::Matrix4d target;
};

const std::vector<MixedChainProblem>& mixed_chain_problems() {
  static const std::vector<MixedChainProblem> problems = [] {
    std::mt19937_64 rng(31);
    std::vector<MixedChainProblem> out;
    for (int k = 0; k < kMixedChains; ++k) {
      Robot robot = test::random_chain(rng, {.min_dof = 5, .max_dof = 8});
      const Eigen::Matrix4d target =
          forward_kinematics(robot, test::random_configuration(robot, rng));
      out.push_back({std::move(robot), target});
    }
    return out;
  }();
  return problems;
}

enum class Tolerance { kStandard, kStrict };

void SolveMixedChains(benchmark::State& state, const std::string& chain, Tolerance tolerance) {
  register_builtin_backends();
  std::optional<Solver> solver;
  try {
    solver.emplace(make_solver(chain));
  } catch (const InputError& error) {  // a backend this build lacks
    state.SkipWithError(error.what());
    return;
  }
  const std::vector<MixedChainProblem>& problems = mixed_chain_problems();
  SolverOptions options;
  const bool strict = tolerance == Tolerance::kStrict;
  options.tol_rot = strict ? 1e-9 : 1e-5;
  options.time_budget_ms = 5.0;
  options.max_restarts = 1000;
  SolveResult result;
  std::size_t k = 0;
  double successes = 0, restarts = 0;
  for (auto _ : state) {
    const MixedChainProblem& problem = problems[k++ % problems.size()];
    const Objective objective(problem.robot, problem.target);
    // Standard: 0.01 mm, the chains' lengths being in mm. Strict: 1e-9·L.
    options.tol_pos = strict ? 1e-9 * problem.robot.length_scale() : 0.01;
    const auto workspace = solver->make_workspace(problem.robot);
    const Eigen::VectorXd seed = problem.robot.nominal_configuration();
    const auto start = std::chrono::steady_clock::now();
    solver->solve(objective, seed, options, *workspace, result);
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    successes += result.converged();
    restarts += result.restarts;
  }
  state.counters["success"] = benchmark::Counter(successes / static_cast<double>(k));
  state.counters["restarts"] = benchmark::Counter(restarts / static_cast<double>(k));
}

#define SCREWIK_MIXED_CHAINS(label, chain, tolerance)          \
  BENCHMARK_CAPTURE(SolveMixedChains, label, chain, tolerance) \
      ->UseManualTime()                                        \
      ->Iterations(kMixedChains)                               \
      ->Unit(benchmark::kMicrosecond)
SCREWIK_MIXED_CHAINS(lm, "lm", Tolerance::kStandard);
SCREWIK_MIXED_CHAINS(niccd_nr, "niccd+nr", Tolerance::kStandard);
SCREWIK_MIXED_CHAINS(nlopt_lbfgs, "nlopt-lbfgs", Tolerance::kStandard);
SCREWIK_MIXED_CHAINS(ceres_lm, "ceres-lm", Tolerance::kStandard);
SCREWIK_MIXED_CHAINS(kdl_nr_jl, "kdl-nr-jl", Tolerance::kStandard);  // the peer
SCREWIK_MIXED_CHAINS(lm_strict, "lm", Tolerance::kStrict);
SCREWIK_MIXED_CHAINS(niccd_nr_strict, "niccd+nr", Tolerance::kStrict);

}  // namespace
}  // namespace screwik
