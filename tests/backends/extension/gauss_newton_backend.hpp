// A backend written outside the library, as a user would write one, to show that adding a backend
// needs only its own folder and one registration line: Gauss–Newton with Armijo backtracking on
// the residual form of f (r = (vec(R − R_e), √λ(P − P_e)), f = ‖r‖²).
//
// One iteration: δ = the minimum-norm least-squares solution of J δ = −r; then the largest
// α in 1, 1/2, …, 1/2^max_backtracks with f(Π(Θ + αδ)) ≤ f(Θ) + armijo · α · ∇fᵀδ, Π the
// projection into the limits; local_minimum when none is. Not lm: no damping, a line search
// instead of a trust region.
#pragma once

#include <string>

#include "screwik/option_check.hpp"
#include "screwik/registry.hpp"
#include "screwik/solve_result.hpp"

namespace screwik::extension {

struct GaussNewtonOptions {
  double armijo = 1e-4;     // the sufficient-decrease constant, in (0, 0.5)
  int max_backtracks = 30;  // halvings of α before giving up (≥ 1)

  // Empty when valid, else the first rule broken (screwik/option_check.hpp).
  std::string problem() const {
    return OptionCheck()
        .require(armijo > 0.0 && armijo < 0.5, "armijo", "in (0, 0.5)", armijo)
        .require(max_backtracks >= 1, "max_backtracks", ">= 1", max_backtracks)
        .problem();
  }
};

// The step this backend records in traces.
inline constexpr StepKind kArmijoStep{"gauss_newton_armijo"};

// Registers "gauss-newton-armijo".
void register_gauss_newton_backend(BackendRegistry& registry);

}  // namespace screwik::extension
