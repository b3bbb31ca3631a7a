#include "screwik/solver.hpp"

#include <chrono>
#include <limits>

#include "screwik/configuration_sampler.hpp"
#include "screwik/error.hpp"

namespace screwik {

Solver::Solver(std::vector<std::shared_ptr<const Backend>> chain) : chain_(std::move(chain)) {
  if (chain_.empty()) throw InputError("a solver needs at least one backend");
  for (const auto& backend : chain_) {
    if (!backend) throw InputError("a solver's chain holds a null backend");
  }
}

std::string Solver::name() const {
  std::string out;
  for (const auto& backend : chain_) {
    if (!out.empty()) out += '+';
    out += backend->name();
  }
  return out;
}

std::unique_ptr<Solver::Workspace> Solver::make_workspace(const Robot& robot) const {
  auto ws = std::make_unique<Workspace>();
  for (const auto& backend : chain_) ws->backends.push_back(backend->make_workspace(robot));
  ws->seed.resize(robot.dof());
  return ws;
}

void Solver::solve(const Objective& objective, const Eigen::VectorXd& seed,
                   const SolverOptions& options, Workspace& ws, SolveResult& result) const {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  if (ws.backends.size() != chain_.size()) {
    result = SolveResult();
    result.backend = name();
    result.message = "the workspace was not made by solver '" + name() + "'";
    return;
  }
  const auto elapsed_ms = [&] {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  };
  const std::optional<double> budget = options.time_budget_ms;
  // Each run gets what is left of the budget; the other options are the caller's.
  RunOptions& run = ws.run;
  run = options.run_options();

  ConfigurationSampler sampler(options.random_seed);
  double best_f = std::numeric_limits<double>::infinity();
  bool have_result = false;
  int iterations = 0;
  int restarts_made = 0;
  bool out_of_time = false;
  const int restarts = std::max(0, options.max_restarts);
  for (int restart = 0; restart <= restarts && !out_of_time; ++restart) {
    if (restart == 0) {
      ws.seed = seed;
    } else {
      sampler.sample(objective.robot(), ws.seed);
      restarts_made = restart;
    }
    for (std::size_t b = 0; b < chain_.size(); ++b) {
      if (budget) {
        const double left = *budget - elapsed_ms();
        if (left <= 0.0 && have_result) {
          out_of_time = true;
          break;
        }
        run.time_budget_ms = std::max(left, 0.0);
      } else {
        run.time_budget_ms.reset();
      }
      chain_[b]->solve(objective, ws.seed, run, *ws.backends[b], ws.attempt);
      iterations += ws.attempt.iterations;
      if (ws.attempt.status == SolveStatus::kInvalidInput) {
        result = ws.attempt;
        result.elapsed_us = 1e3 * elapsed_ms();
        return;
      }
      const bool better = ws.attempt.converged() || !have_result || ws.attempt.f < best_f;
      if (better) {
        result = ws.attempt;
        result.restart = restart;
        best_f = ws.attempt.f;
        have_result = true;
      }
      if (ws.attempt.converged()) {
        result.iterations = iterations;
        result.restarts = restarts_made;
        result.elapsed_us = 1e3 * elapsed_ms();
        return;
      }
      if (ws.attempt.status == SolveStatus::kTimeLimit) {
        out_of_time = true;
        break;
      }
    }
  }
  result.iterations = iterations;
  result.restarts = restarts_made;
  result.elapsed_us = 1e3 * elapsed_ms();
  if (out_of_time || (budget && elapsed_ms() >= *budget)) {
    result.status = SolveStatus::kTimeLimit;
    result.message = "time budget spent without reaching the tolerances";
  }
}

SolveResult Solver::solve(const Objective& objective, const Eigen::VectorXd& seed,
                          const SolverOptions& options) const {
  auto ws = make_workspace(objective.robot());
  SolveResult result;
  solve(objective, seed, options, *ws, result);
  return result;
}

}  // namespace screwik
