// The native solvers, which need nothing beyond the core: the paper's four,
//   "nr"    Newton–Raphson on the twist error (Modern Robotics §6.2.2), the paper's baseline;
//   "ccd"   cyclic coordinate descent, one joint at a time in closed form (eqs. 54–55);
//   "iccd"  improved CCD, Algorithm 1: consecutive parallel revolute joints and consecutive
//           prismatic joints move together as groups;
//   "niccd" Newton + ICCD, Algorithm 2, with the λ-rescaling escape from local minima;
// and one that is not from the paper:
//   "lm"    Levenberg–Marquardt on the residual form of the same objective, the default solver.
//
// Each takes its options struct below, or the same fields as key=value settings:
//   make_backend("lm", LevenbergMarquardtOptions{.stall_iterations = 4})
//   make_backend("lm", BackendSettings{{"stall_iterations", "4"}})
// Every native backend handles at most 64 joints.
#pragma once

#include "screwik/registry.hpp"
#include "screwik/solve_result.hpp"

namespace screwik {

// Registers nr, ccd, iccd, niccd and lm (idempotent). A consumer of screwik::native alone calls
// it once, before make_backend("lm") or make_solver("lm+niccd") (screwik/registry.hpp).
void register_native_backends(BackendRegistry& registry = BackendRegistry::global());

// lm's options.
struct LevenbergMarquardtOptions {
  // μ₀ = initial_damping · max_i (JᵀJ)_ii / D_ii at the seed (> 0).
  double initial_damping = 1e-3;
  // Stop with local_minimum after this many consecutive accepted steps that lower f by less than
  // the fraction `stall_decrease` (in [0, 1)) of f (≥ 0; 0: never), or when μ reaches
  // max_damping · max_i (JᵀJ)_ii / D_ii (> initial_damping). Neither when both tolerances are 0:
  // then lm runs to the iteration limit, as every backend does.
  int stall_iterations = 8;
  double stall_decrease = 0.01;
  double max_damping = 1e10;

  // Empty when valid, else the first rule broken (option_check.hpp), as above.
  std::string problem() const;
};

// nr's and ccd's options.
struct NativeOptions {
  // ε₂ of Algorithm 2 (and of eq. 18 for CCD): an outer step shorter than this, in
  // configuration_distance, counts as "Θ did not move" (≥ 0).
  double epsilon_2 = 1e-10;
  // Stop with local_minimum after this many iterations without lowering f by a relative 1e-9
  // (≥ 0; 0: never, the default: NICCD's escapes and NR's non-monotone steps often succeed after
  // 25 or more such iterations). Ignored when both tolerances are 0.
  int stall_iterations = 0;

  // Empty when valid, else the first rule broken (option_check.hpp), as above.
  std::string problem() const;
};

// How a Newton step treats a Hessian that is not positive definite (iccd, niccd).
enum class NewtonMode {
  // Eigenvalues inverted by magnitude, backtracked, with descent fallbacks (the default; see
  // docs/native-solvers.md).
  kSafeguarded,
  // Eq. 10 as printed: −pinv(H)∇f, taken whole.
  kPseudoinverse,
};

// iccd's and niccd's options (settings: epsilon_ca, max_inner, newton = safeguarded | pinv,
// rescale_factor, epsilon_2, stall_iterations).
struct NiccdOptions {
  // ε_ca: Algorithm 1's inner loop stops when a group moves less than this (≥ 0).
  double epsilon_ca = 1e-10;
  // Cap on Algorithm 1's inner loop (≥ 1).
  int max_inner = 20;
  NewtonMode newton = NewtonMode::kSafeguarded;
  // NICCD's λ-rescaling: t is multiplied or divided by this at each escape (> 0).
  double rescale_factor = 1000.0;
  // As in NativeOptions.
  double epsilon_2 = 1e-10;
  int stall_iterations = 0;

  // Empty when valid, else the first rule broken (option_check.hpp), as above.
  std::string problem() const;
};

// The step kinds of the native backends' traces.
namespace steps {
inline constexpr StepKind kNewton{"newton"};                          // niccd: Newton step
inline constexpr StepKind kIccd{"iccd"};                              // an ICCD pass
inline constexpr StepKind kCcd{"ccd"};                                // a CCD sweep
inline constexpr StepKind kRescaledIccd{"rescaled_iccd"};             // niccd: λ-rescaling escape
inline constexpr StepKind kHalfTurn{"half_turn"};                     // niccd: a joint turned by π
inline constexpr StepKind kJacobianPseudoinverse{"jacobian_pinv"};    // nr
inline constexpr StepKind kDampedGaussNewton{"damped_gauss_newton"};  // lm: accepted step
inline constexpr StepKind kRejected{"rejected"};  // lm: a trial step that did not lower f
}  // namespace steps

}  // namespace screwik
