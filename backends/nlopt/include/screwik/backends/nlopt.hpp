// NLopt's gradient-based local optimisers behind the Backend interface, minimising f of eq. 22
// with its analytic gradient (objective.hpp):
//   "nlopt-lbfgs"    NLOPT_LD_LBFGS, low-storage BFGS (the "NLopt BFGS" peer);
//   "nlopt-slsqp"    NLOPT_LD_SLSQP, sequential least-squares quadratic programming;
//   "nlopt-tnewton"  NLOPT_LD_TNEWTON_RESTART, truncated Newton with steepest-descent restarts.
//                    Not the preconditioned LD_TNEWTON_PRECOND_RESTART: in NLopt 2.7.1 its
//                    preconditioner reads uninitialised memory on the first iteration (valgrind:
//                    luksan_pnet, "depends on uninitialised value(s)"), so its results change
//                    with the heap's history and differ between threads.
//
// NLopt counts evaluations, not iterations, so here one iteration is one evaluation of f and ∇f
// after the seed's: max_iterations = N allows N + 1 evaluations (NLopt's maxeval). The run is
// stopped from inside the objective (nlopt_force_stop) at the first evaluated point that meets
// the eq-77 tolerances, when the time budget is spent, or when the evaluations run out; what is
// left of the budget is also NLopt's maxtime. The result is the converged point, or else the
// evaluated point with the lowest f.
//
// NLopt's result codes map to statuses as: our converged point → converged; MAXEVAL_REACHED or
// the evaluations running out → iteration_limit; MAXTIME_REACHED or the budget → time_limit;
// INVALID_ARGS → invalid_input; SUCCESS, FTOL/XTOL/STOPVAL_REACHED, ROUNDOFF_LIMITED and FAILURE
// (NLopt stopped by its own rules without meeting ours) → local_minimum, with NLopt's code in
// the message.
//
// L-BFGS and truncated Newton (Lukšan's codes) are handed 100·f by default: they stop on an
// absolute gradient norm of 1e-8, which f itself reaches short of strict tolerances (larger factors
// break their line searches). Scaling f does not move its minimisers. SLSQP gets f.
//
// Joint limits are NLopt's bounds; a seed outside them is clamped into them first. Continuous
// joints are unbounded, except for SLSQP, which gets ±4π (unbounded, its first quasi-Newton steps
// fly off to angles of 1e6 rad, where an angle has only 1e-10 rad of resolution), and are
// returned wrapped to (−π, π].
//
// Each takes NloptOptions below, or the same fields as key=value settings:
//   make_backend("nlopt-lbfgs", NloptOptions{.objective_scale = 10})
//   make_backend("nlopt-lbfgs", BackendSettings{{"objective_scale", "10"}})
//
// Cost: the nlopt_opt is made once per workspace (one per thread: NLopt objects are not
// thread-safe). NLopt allocates its work arrays on every solve; the L-BFGS memory is set to 10
// vectors, because NLopt's default sizes it from a 10 MB budget that it allocates and clears on
// every solve.
#pragma once

#include <optional>
#include <string>

#include "screwik/registry.hpp"

namespace screwik {

// Registers nlopt-lbfgs, nlopt-slsqp and nlopt-tnewton.
void register_nlopt_backends(BackendRegistry& registry = BackendRegistry::global());

// nlopt-lbfgs', nlopt-slsqp's and nlopt-tnewton's options.
struct NloptOptions {
  // NLopt's relative stopping tolerances on f and on Θ (≥ 0), which end a run stuck in a local
  // minimum.
  double ftol_rel = 1e-14;
  double xtol_rel = 1e-14;
  // The factor on f handed to NLopt (> 0); unset: the algorithm's own, 100 for L-BFGS and
  // truncated Newton, 1 for SLSQP (see above).
  std::optional<double> objective_scale;

  // Empty when valid, else the first rule broken (option_check.hpp), as above.
  std::string problem() const;
};

}  // namespace screwik
