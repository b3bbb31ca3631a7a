// Ceres Solver behind the Backend interface. The objective is given in its residual form,
// r(Θ) = (vec(R − R_e), √λ(P − P_e)) with ‖r‖² = f of eq. 22, and its analytic Jacobian
// (objective.hpp), and minimised by a trust-region method:
//   "ceres-lm"      Levenberg–Marquardt
//   "ceres-dogleg"  Powell's dogleg
//
// One iteration is one Ceres trust-region iteration: one linear solve for the step and one
// evaluation at the candidate point, whether the step is accepted or not. max_iterations is
// Ceres' max_num_iterations; what is left of the time budget is max_solver_time_in_seconds, and
// the budget is also checked by screwik's clock after every iteration. The run stops as soon as
// the current iterate meets the eq-77 tolerances (an IterationCallback), and Ceres' own stopping
// rules are set so tight that they only end a run stuck in a local minimum.
//
// Joint limits are parameter bounds; a seed outside them is clamped into them first. Continuous
// joints are unbounded and returned wrapped to (−π, π].
//
// Each takes CeresOptions below, or the same fields as key=value settings:
//   make_backend("ceres-lm", CeresOptions{.function_tolerance = 1e-10})
//   make_backend("ceres-lm", BackendSettings{{"function_tolerance", "1e-10"}})
//
// Cost: the ceres::Problem is built once per workspace, but every run pays Ceres' preprocessing
// (a reduced copy of the problem, an evaluator and a dense QR solver), and Ceres allocates.
#pragma once

#include <string>

#include "screwik/registry.hpp"

namespace screwik {

// Registers ceres-lm and ceres-dogleg.
void register_ceres_backends(BackendRegistry& registry = BackendRegistry::global());

// ceres-lm's and ceres-dogleg's options.
struct CeresOptions {
  // Ceres' relative stopping tolerances on the cost, the gradient and the step (≥ 0): so tight
  // that they end only a run stuck in a local minimum, never one on its way to the tolerances.
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-20;
  double parameter_tolerance = 1e-14;
  // Ceres' initial trust-region radius (> 0; Ceres' own default).
  double initial_trust_region_radius = 1e4;

  // Empty when valid, else the first rule broken (option_check.hpp), as above.
  std::string problem() const;
};

}  // namespace screwik
