#include "screwik/batch.hpp"

#include <atomic>
#include <exception>
#include <limits>
#include <mutex>
#include <string>
#include <thread>

#include "screwik/error.hpp"
#include "screwik/objective.hpp"

namespace screwik {

BatchSolver::BatchSolver(const Solver& solver, const Robot& robot, int threads)
    : solver_(solver), robot_(robot), nominal_seed_(robot.nominal_configuration()) {
  if (threads < 1) {
    throw InputError("a batch needs at least one thread, got " + std::to_string(threads));
  }
  for (int t = 0; t < threads; ++t) workspaces_.push_back(solver.make_workspace(robot));
}

namespace {

// No solution, with `status`: q and the errors are NaN.
void mark_unsolved(SolveResult& result, const Target& target, SolveStatus status, int dof,
                   std::size_t index, const std::string& why) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  result.q.setConstant(dof, nan);
  result.err_rot = result.err_pos = result.err_angle = result.f = nan;
  result.goal_label = to_string(target.goal ? target.goal->kind() : GoalKind::kPose);
  result.backend.clear();
  result.trace.clear();
  result.status = status;
  result.message = "target " + std::to_string(index) + ": " + why;
  result.iterations = 0;
  result.restart = 0;
  result.restarts = 0;
  result.elapsed_us = 0.0;
}

}  // namespace

BatchSummary BatchSolver::solve(const std::vector<Target>& targets, const SolverOptions& options,
                                std::vector<SolveResult>& results, const BatchControl& control,
                                const SearchHooks& hooks) {
  const std::size_t total = targets.size();
  results.resize(total);
  solved_.assign(total, 0);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex progress_mutex;
  std::size_t done = 0;
  std::exception_ptr failure;
  // The batch's stop (else the options' own) is each solve's stop. (The copy allocates only for
  // options that hold vectors: consistency limits or posture values.)
  SolverOptions target_options = options;
  if (control.stop.stop_possible()) target_options.stop = control.stop;
  const std::stop_token& stop = target_options.stop;

  const auto solve_target = [&](std::size_t i, Solver::Workspace& ws) {
    const Target& target = targets[i];
    SolveResult& result = results[i];
    const Eigen::VectorXd& seed = target.seed ? *target.seed : nominal_seed_;
    try {
      robot_.check_configuration(seed, "seed");
      const Objective objective(robot_, target.goal_to_reach());
      solver_.solve(objective, seed, target_options, hooks, ws, result);
    } catch (const InputError& error) {
      mark_unsolved(result, target, SolveStatus::kInvalidInput, robot_.dof(), i, error.what());
    }
  };
  const auto work = [&](Solver::Workspace& ws) {
    try {
      while (!stop.stop_requested() && !failed.load(std::memory_order_relaxed)) {
        const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
        if (i >= total) return;
        solve_target(i, ws);
        solved_[i] = 1;
        if (control.progress) {
          // A progress call that throws stops the batch under the same lock, so that no other
          // thread calls progress after it.
          const std::lock_guard lock(progress_mutex);
          if (failure) return;
          try {
            control.progress(++done, total);
          } catch (...) {
            failure = std::current_exception();
            failed.store(true);
            return;
          }
        }
      }
    } catch (...) {
      const std::lock_guard lock(progress_mutex);
      if (!failure) failure = std::current_exception();
      failed.store(true);
    }
  };

  {
    std::vector<std::jthread> helpers;
    const std::size_t helper_count =
        std::min<std::size_t>(workspaces_.size() - 1, total > 0 ? total - 1 : 0);
    helpers.reserve(helper_count);
    for (std::size_t t = 0; t < helper_count; ++t) {
      helpers.emplace_back([&work, &ws = *workspaces_[t + 1]] { work(ws); });
    }
    work(*workspaces_[0]);
  }  // joins the helpers
  if (failure) std::rethrow_exception(failure);

  BatchSummary summary;
  for (std::size_t i = 0; i < total; ++i) {
    if (!solved_[i]) {
      mark_unsolved(results[i], targets[i], SolveStatus::kStopped, robot_.dof(), i,
                    "not solved: the batch was stopped");
    } else if (results[i].status != SolveStatus::kStopped) {
      ++summary.solved;
    }
  }
  summary.stopped = summary.solved < total;
  return summary;
}

std::vector<SolveResult> solve_batch(const Solver& solver, const Robot& robot,
                                     const std::vector<Target>& targets,
                                     const SolverOptions& options, int threads,
                                     const BatchControl& control, const SearchHooks& hooks) {
  BatchSolver batch(solver, robot, threads);
  std::vector<SolveResult> results;
  batch.solve(targets, options, results, control, hooks);
  return results;
}

}  // namespace screwik
