// The Orocos KDL position IK solvers, the well-known peers, behind the Backend interface:
//   "kdl-nr-jl"  ChainIkSolverPos_NR_JL: Newton–Raphson with ChainFkSolverPos_recursive and the
//                ChainIkSolverVel_pinv velocity solver, clamping each iterate into the limits;
//   "kdl-lma"    ChainIkSolverPos_LMA: Levenberg–Marquardt with KDL's default task-space
//                weights (1, 1, 1 on position, 0.01 on rotation).
//
// The robot is converted to a KDL::Chain (segment i: joint i's screw axis in the base frame at
// Θ = 0; every tip frame the identity except the last, which is M; see src/kdl_chain.hpp), in
// metres: a model in any unit screwik knows (length_unit.hpp) is rescaled, because LMA's weights
// and both solvers' eps assume metres (a model without a known unit is scaled by 1/L).
//
// One iteration is one iteration of the KDL solver: for NR_JL one forward kinematics, one
// pseudoinverse velocity solve and one clamped update; for LMA one damped step, accepted or not.
// Neither solver has a time budget, so a run drives them in slices of `slice_iterations`
// iterations, each slice seeded with the last iterate, and checks screwik's clock and the eq-77
// errors between slices. NR_JL keeps no state between iterations, so slicing does not change its
// iterates; LMA restarts its damping at every slice, which is why slices are 50 iterations long
// (shorter slices cost LMA most of its successes within a 5 ms budget; docs/benchmark.md). Under
// a time budget, a slice is one iteration long once what is left of the budget may not hold a
// full slice (timed from the workspace's earlier slices), so that a run overruns its budget by
// at most about one iteration. A run that can be stopped (RunOptions::stop, which a Solver's
// SolverOptions inherit) uses slices of at most kStoppableSliceIterations, and ends within one
// slice of the request. That bound is the default slice, so that a run that can be stopped (every
// Python batch and trajectory, for Ctrl-C) solves as one that cannot: LMA in slices of 10 converged
// on none of 300 random UR5 targets at Err_R <= 1e-5, against 88 % in slices of 50
// (docs/benchmark.md).
//
// KDL's own eps is set from our tolerances so that KDL does not stop before they hold: NR_JL
// tests each twist component, so eps = min(tol_pos/√3, tol_rot/√6); LMA tests the weighted twist
// norm, so eps = min(tol_pos, 0.01·tol_rot/√2) (Err_R ≤ √2 × the rotation angle). KDL's twist
// difference reads rotations below about 5e-7 rad as none (Rotation::GetRotAngle takes a nearly
// symmetric matrix for the identity), so neither backend reaches Err_R much below 1e-6: a solve
// that KDL ends as converged while the eq-77 errors are above tolerance is a local_minimum that
// says so. The standard tolerance (Err_R ≤ 1e-5) is within reach; the strict one is not.
//
// Joint limits: NR_JL keeps every iterate within them. LMA ignores them: a revolute joint outside
// its limits is moved by whole turns into them when that is possible, and a solution that stays
// outside is reported as a failure (local_minimum, "outside the joint limits"), never as
// converged, and returned clamped into the limits (as every backend's Θ is). Continuous joints
// are returned wrapped to (−π, π].
//
// The objective's λ only enters the reported f: KDL weighs the pose error its own way.
//
// Each takes KdlOptions below, or the same field as a key=value setting:
//   make_backend("kdl-nr-jl", KdlOptions{.slice_iterations = 20})
//   make_backend("kdl-nr-jl", BackendSettings{{"slice_iterations", "20"}})
//
// KDL objects are not thread-safe (KDL::Joint caches its last pose): each workspace has its own
// chain and solvers, so one workspace per thread is safe.
#pragma once

#include <string>

#include "screwik/registry.hpp"

namespace screwik {

// Registers kdl-nr-jl and kdl-lma.
void register_kdl_backends(BackendRegistry& registry = BackendRegistry::global());

// The longest slice of a run that can be stopped: a stop ends it within this many iterations.
inline constexpr int kStoppableSliceIterations = 50;

// kdl-nr-jl's and kdl-lma's options.
struct KdlOptions {
  // The iterations of one slice, between two checks of the clock and of the eq-77 errors (≥ 1;
  // see above for why LMA needs long ones).
  int slice_iterations = 50;

  // Empty when valid, else the first rule broken (option_check.hpp), as above.
  std::string problem() const;
};

}  // namespace screwik
