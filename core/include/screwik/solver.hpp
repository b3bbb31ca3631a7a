// A Solver runs an ordered chain of backends (written "niccd+ceres-lm" on the command line):
// each runs from the seed until one converges. Then it makes random restarts from new seeds
// drawn within the limits, the way TRAC-IK spends its timeout, bounded by the time budget and by
// a maximum restart count. Restart k always uses the k-th seed of a generator seeded by
// `random_seed`, so a run is reproducible whenever the restart count is the bound that binds.
//
// Selection (selection.hpp): with `first` the Solver stops at the first solution that converges.
// Every other criterion searches — restarts go on after a solution converges, until the time
// budget or the restart bound, whichever comes first — and returns the best of the distinct
// solutions seen; so does solve_all, which returns them all.
//
// A caller can hook into the search (SearchHooks, search.hpp): refuse candidates, rank solutions
// by its own cost and receive each solution as it is found; SolverOptions::stop stops the search
// from another thread.
// The hook-free overloads are that same search with no hooks.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "screwik/backend.hpp"
#include "screwik/posture.hpp"
#include "screwik/search.hpp"
#include "screwik/selection.hpp"
#include "screwik/workspace.hpp"

namespace screwik {

// The time budget of a search (a selection other than first, or solve_all) when SolverOptions
// gives none, TRAC-IK's default timeout. A budget above kLongestBudgetMs (e.g. infinity) is none:
// the search is then bounded by max_restarts alone, and reproducible.
inline constexpr double kDefaultSearchBudgetMs = 5.0;
// Two converged solutions are the same when their solution_distance (joint_configuration.hpp:
// radians, lengths divided by L, full-turn joints modulo 2π) is below this.
inline constexpr double kSameSolutionDistance = 1e-3;

// The options of a whole solve: every backend run of the chain, from the seed and from every
// restart, then the posture phase. The fields of RunOptions (run_options.hpp) are declared there
// once: the tolerances, the iteration limit and the trace apply to each backend run, the stop
// token to the whole search, and time_budget_ms is the budget of the whole solve (chain, restarts
// and posture phase together): the Solver starts one Deadline (deadline.hpp) when the solve starts
// and every run reads it. Unset, a search (a selection other than first, solve_all, a cost hook)
// is bounded by kDefaultSearchBudgetMs, kFirst by max_iterations and max_restarts alone, and a
// posture phase by what is left of the search's budget, else (kFirst) by kDefaultSearchBudgetMs
// from its own start. 0 is one step of the first backend.
struct SolverOptions : RunOptions {
  // Replaces the objective's λ (eq. 22) for every backend of the chain; unset keeps it. The
  // Solver builds the objective with it once per solve.
  std::optional<double> lambda;
  // Random restarts after the chain fails from the seed. A single run misses some reachable
  // targets that a restart from another seed reaches (docs/native-solvers.md).
  int max_restarts = 100;
  // Seeds the restarts' generator.
  std::uint64_t random_seed = 1;
  // Which converged solution to return (selection.hpp); all but kFirst search the whole budget.
  Selection select = Selection::kFirst;
  // A secondary objective (posture.hpp), improved after the solve converges: each step moves along
  // its gradient projected onto the null space of the pose's Jacobian, then runs the chain once
  // from there, and is kept only when that converges (the goal stays within the tolerances, by
  // screwik's FK) and the cost went down. Every goal kind takes it; the projection keeps the whole
  // pose, so for a goal that leaves components free it explores only part of the freedom.
  PostureOptions posture;
  // MoveIt's consistency limits: empty for none, else one bound per joint (≥ 0, infinity: free)
  // on |q − seed| around the caller's seed, in radians (model length units for prismatic joints).
  // Restart seeds are drawn within them, and a converged candidate outside them is refused
  // (counted in SolveResult::rejected_by_limits). A joint that spans a full turn is first moved by
  // whole turns to the value nearest the seed (nearest_turn; continuous joints are compared
  // modulo 2π), so the returned q is within them.
  Eigen::VectorXd consistency_limits;

  // Empty when valid, else the first rule broken: RunOptions::problem(), a set lambda finite and
  // > 0, max_restarts ≥ 0, PostureOptions::problem(). (What depends on the robot — the sizes of
  // the posture vectors and of the consistency limits — is checked by each solve.)
  std::string problem() const;
};

// The budget of the search of a solve with `options` in ms, searching (`search`: a selection
// other than first, solve_all or a cost hook) or not: options.time_budget_ms, else
// kDefaultSearchBudgetMs for a search, else none.
std::optional<double> solve_budget_ms(const SolverOptions& options, bool search);

// Why `limits` cannot be a robot's consistency limits (SolverOptions::consistency_limits: empty,
// or robot.dof() values ≥ 0, infinity allowed), naming the joint and the value; empty when they
// can. The Solver, the CLI and Python all check with this.
std::string consistency_limits_problem(const Robot& robot, const Eigen::VectorXd& limits);

class Solver {
 public:
  // Throws InputError for an empty chain or a null backend.
  explicit Solver(std::vector<std::shared_ptr<const Backend>> chain);

  // "a+b+c", the names of the chain.
  std::string name() const;
  const std::vector<std::shared_ptr<const Backend>>& chain() const { return chain_; }

  // One workspace per backend of the chain, for one robot; one per thread.
  class Workspace {
   public:
    std::vector<std::unique_ptr<BackendWorkspace>> backends;
    Eigen::VectorXd seed;
    SolveResult attempt;
    // The distinct converged solutions of the last search, in the order found (each as its
    // backend returned it); valid until the next solve with this workspace.
    std::span<const Solution> found_solutions() const {
      return {solutions.data(), static_cast<std::size_t>(solutions_found)};
    }
    // Their storage: the first `solutions_found` entries (the others are kept for reuse).
    std::vector<Solution> solutions;
    int solutions_found = 0;
    std::optional<screwik::Workspace> kinematics;  // for the Jacobian measures
    std::optional<PostureWorkspace> posture;
  };
  std::unique_ptr<Workspace> make_workspace(const Robot& robot) const;

  // The best result found: the converged one options.select picks (kFirst: the first), else the
  // one with the lowest f. Its `backend` and `restart` say which backend and which restart
  // produced it; `iterations` and `elapsed_us` add up every attempt, `restarts` counts the
  // restarts made, `selected_by` is options.select and `solutions_seen` the number of distinct
  // converged solutions met (kFirst: 1 or 0); status time_limit when the budget ran out before any
  // converged. With kClosest, limited joints that span a full turn are moved by whole turns to
  // the representative nearest the seed (nearest_turn). Bad input (a seed, an option, a workspace
  // for another robot, posture options that do not fit the robot) is kInvalidInput with a message,
  // never an exception. With a posture, the converged result is then improved as
  // SolverOptions::posture says, within what is left of the time budget; `posture_steps` counts
  // the steps kept.
  //
  // With hooks (search.hpp), only candidates within options.consistency_limits that `accept`
  // takes are solutions (and posture steps); with none, the status is kRejected and
  // rejected_by_accept / rejected_by_limits count the refusals. A `cost` replaces options.select
  // (selected_by kCustom); `on_solution` sees each distinct solution and may end the search; a stop
  // requested on options.stop ends the search with kStopped. An exception from a hook propagates.
  // Allocates nothing after the workspace's first solve, beyond what the hooks themselves do.
  void solve(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
             const SolverOptions& options, const SearchHooks& hooks, Workspace& workspace,
             SolveResult& result) const;
  void solve(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
             const SolverOptions& options, Workspace& workspace, SolveResult& result) const;
  // The same solve, ending at the earlier of `deadline` and the solve's own budget
  // (solve_budget_ms) from now: how a caller with a deadline of its own (a planner, each point of
  // solve_trajectory) shares it. A passed deadline still makes one step of the first backend.
  void solve(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
             const SolverOptions& options, const SearchHooks& hooks, const Deadline& deadline,
             Workspace& workspace, SolveResult& result) const;
  SolveResult solve(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                    const SolverOptions& options = {}, const SearchHooks& hooks = {}) const;

  // Searches as a selection other than first does, whatever options.select is; every distinct
  // converged solution found is then workspace.found_solutions(), and `result` the one
  // options.select picks, as solve would return it. Allocates only when the workspace's list of
  // solutions grows. With hooks, as solve: only accepted solutions within the consistency limits
  // are listed.
  void solve_all(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                 const SolverOptions& options, const SearchHooks& hooks, Workspace& workspace,
                 SolveResult& result) const;
  void solve_all(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                 const SolverOptions& options, Workspace& workspace, SolveResult& result) const;
  std::vector<Solution> solve_all(const Objective& objective,
                                  const Eigen::Ref<const Eigen::VectorXd>& seed,
                                  const SolverOptions& options = {},
                                  const SearchHooks& hooks = {}) const;

 private:
  // The one solve behind solve and solve_all (search_all: go on after a solution converges,
  // whatever options.select is), until `deadline` or the solve's own budget.
  void solve_until(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                   const SolverOptions& options, const SearchHooks& hooks, bool search_all,
                   const Deadline& deadline, Workspace& workspace, SolveResult& result) const;
  // The search and the posture phase, with `objective` carrying options.lambda and `deadline` the
  // solve's.
  void search(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
              const SolverOptions& options, const SearchHooks& hooks, bool search_all,
              const Deadline& deadline, Workspace& workspace, SolveResult& result) const;
  void improve_posture(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                       const SolverOptions& options, const SearchHooks& hooks,
                       const Deadline& deadline, Workspace& workspace, SolveResult& result) const;

  std::vector<std::shared_ptr<const Backend>> chain_;
};

}  // namespace screwik
