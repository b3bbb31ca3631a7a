// One-joint updates in closed form and the Gauss–Seidel sweep over a run of joints that CCD
// (every joint) and ICCD (the joints of one group) are made of.
#pragma once

#include <vector>

#include "joint_decomposition.hpp"
#include "screwik/objective.hpp"

namespace screwik::native {

// The minimiser of f(θ) = c + r1 sin θ + r2 cos θ, i.e. eq. 55, θ = atan2(−r1, −r2): the global
// minimiser along a revolute joint (docs/errata.md). Within limits [lower, upper] the nearest
// feasible angle to it (f grows with the angular distance from the minimiser). Keeps `current` when
// f is flat along the joint (r1 = r2 = 0).
double minimize_revolute(const JointCoefficients& c, const Joint& joint, double current);

// The minimiser θ = −r4/r3 = (P_t − P_a)ᵀv along a prismatic joint (eq. 54 corrected,
// docs/errata.md 2), clamped into the limits (exact: f is quadratic in θ). Keeps `current` when
// f does not depend on the joint (r3 = 0: an orientation goal).
double minimize_prismatic(const JointCoefficients& c, const Joint& joint, double current);

// Updates joints [first, first + count) of q one after the other, each to its one-joint minimiser
// with every other joint fixed at its latest value (eq. 55 / eq. 54; inside a group this is
// eq. 67, eq. 72 and Appendix B written out). Never raises f. Runs forward kinematics on q first;
// `suffix` holds robot.dof() transforms (compute_suffixes).
void coordinate_sweep(const Objective& objective, Eigen::Ref<Eigen::VectorXd> q, int first,
                      int count, Workspace& ws, std::vector<Eigen::Matrix4d>& suffix);

}  // namespace screwik::native
