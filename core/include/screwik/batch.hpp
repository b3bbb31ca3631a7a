// Many targets solved on several threads: one Solver::Workspace per thread, the const robot and
// solver shared, the targets handed out one at a time (a slow target does not hold up a thread's
// share).
//
// Determinism: target i is solved exactly as Solver::solve would solve it alone, with the same
// options. Its random restarts come from a generator seeded by options.random_seed inside that
// solve (restart k always uses the k-th seed), never from a stream shared between targets, so
// which thread takes which target changes nothing. When the restart bound binds (no time budget),
// the results are identical, bit for bit, for any thread count.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <stop_token>
#include <vector>

#include "screwik/robot.hpp"
#include "screwik/search.hpp"
#include "screwik/solve_result.hpp"
#include "screwik/solver.hpp"
#include "screwik/target.hpp"

namespace screwik {

// Called after each target is solved, with the number solved so far (strictly increasing) and the
// total. Calls are serialised, but come from the solving threads. An exception it throws stops
// the batch and is rethrown by BatchSolver::solve once every thread has finished.
using BatchProgress = std::function<void(std::size_t done, std::size_t total)>;

struct BatchControl {
  // Once stop is requested, no further target is started, and the solves in progress end as a
  // search does when its SolverOptions::stop is requested (it is passed to each solve as its stop).
  std::stop_token stop;
  BatchProgress progress;
};

struct BatchSummary {
  std::size_t solved = 0;  // targets solved (all of them unless stopped)
  bool stopped = false;    // the stop was requested before every target was solved
};

// Solves batches of targets for one robot with one solver, on `threads` threads. Holds a
// workspace per thread and the robot's nominal seed, so that after the first batch (the warm-up)
// solving allocates nothing per target: results are written into the caller's vector, whose
// entries keep their storage from one batch to the next. Refers to `solver` and `robot`, which
// must outlive it.
class BatchSolver {
 public:
  // Throws InputError unless threads ≥ 1.
  BatchSolver(const Solver& solver, const Robot& robot, int threads);
  BatchSolver(const Solver&&, const Robot&, int) = delete;
  BatchSolver(const Solver&, const Robot&&, int) = delete;

  int threads() const { return static_cast<int>(workspaces_.size()); }

  // results[i] is the result of targets[i] (its goal, Target::goal_to_reach), from its seed or,
  // without one, from the robot's nominal configuration. A target whose pose is not a rigid
  // transform, or whose seed has the wrong length or is not finite, gets kInvalidInput, NaN q and
  // errors, and a message naming it. A target that the stop ended gets kStopped, as Solver::solve
  // says, and one it left unsolved kStopped with NaN q and errors ("not solved: the batch was
  // stopped"); neither counts as solved. Each target is solved with `hooks` (and options.stop
  // replaced by control.stop, when that can be requested), called from every thread of the batch:
  // they must be thread-safe. One thread runs on the calling thread; the others are started for the
  // batch and joined before it returns. `results` is resized to targets.size().
  BatchSummary solve(const std::vector<Target>& targets, const SolverOptions& options,
                     std::vector<SolveResult>& results, const BatchControl& control = {},
                     const SearchHooks& hooks = {});

 private:
  const Solver& solver_;
  const Robot& robot_;
  Eigen::VectorXd nominal_seed_;
  std::vector<std::unique_ptr<Solver::Workspace>> workspaces_;
  std::vector<char> solved_;  // per target of the batch in progress
};

// One batch with a BatchSolver of its own (workspaces made for this call).
std::vector<SolveResult> solve_batch(const Solver& solver, const Robot& robot,
                                     const std::vector<Target>& targets,
                                     const SolverOptions& options, int threads,
                                     const BatchControl& control = {},
                                     const SearchHooks& hooks = {});

}  // namespace screwik
