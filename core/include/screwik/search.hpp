// What a caller such as a motion planner hooks into a Solver's search (MoveIt's IKCallbackFn and
// IKCostFn, Ceres's IterationCallback): a test that refuses a candidate, a cost to rank the
// solutions by, a stream of the solutions found, and a token that stops the search.
//
// Threading: BatchSolver calls the same hooks from several threads at once, so hooks given to a
// batch must be thread-safe. A single solve calls them on the calling thread, between backend
// runs (never from inside one).
//
// Exceptions: an exception thrown by a hook ends the search and reaches the caller of the solve;
// the workspace stays usable for the next solve.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <stop_token>

#include "screwik/solve_result.hpp"

namespace screwik {

struct SearchHooks {
  // Called on each converged candidate that is within SolverOptions::consistency_limits; false
  // refuses it (a collision check, say). A refused candidate is not a solution: the search goes on
  // from new seeds within the time budget and the restart bound. Empty: every candidate is
  // accepted.
  std::function<bool(const Eigen::Ref<const Eigen::VectorXd>&)> accept;
  // The cost of an accepted solution, lower is better. When given it replaces
  // SolverOptions::select: the search goes on to the time budget or the restart bound, as the
  // search selections do, returns the distinct solution of least cost, and reports
  // Selection::kCustom.
  std::function<double(const Eigen::Ref<const Eigen::VectorXd>&)> cost;
  // Called once for each distinct accepted solution, in the order found. Returning false ends the
  // search: the result is then the best solution so far, with status converged.
  std::function<bool(const Solution&)> on_solution;
  // A stop requested from any thread ends the search, with status stopped (the result keeps the
  // best solution found so far, if any, in q). Each backend honours it within its own unit of work:
  // the native backends and Ceres within one iteration, NLopt within one objective evaluation,
  // KDL within one slice of at most 50 iterations.
  std::stop_token stop;
};

}  // namespace screwik
