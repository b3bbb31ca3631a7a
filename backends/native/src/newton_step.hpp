// The Newton step of eq. 10, Θ ← Θ − pinv(H)∇f, on the whole Hessian or on a group's block.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "fixed_capacity.hpp"
#include "screwik/backends/native.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/objective.hpp"

namespace screwik::native {

// The candidate steps of one Newton iteration, for joints [first, first + size).
struct NewtonCandidates {
  DofVector step;     // eq. 10 (kPseudoinverse) or −V|Λ|⁺Vᵀg (kSafeguarded)
  DofVector descent;  // kSafeguarded: −V·diag(1/max(|λ|, 1e-8·max|λ|))·Vᵀg, always downhill
  DofVector curvature;  // kSafeguarded: the most negative curvature direction, oriented downhill
  bool positive_definite = false;   // every eigenvalue of the system above 1e-12·max|λ|
  bool negative_curvature = false;  // `curvature` holds a direction
};

// The factorisations and the scaled system newton_step reuses from call to call.
struct NewtonSolvers {
  explicit NewtonSolvers(int dof)
      : eigen(dof), cholesky(dof), system(dof, dof), rhs(dof), scale(dof) {}
  Eigen::SelfAdjointEigenSolver<DofMatrix> eigen;
  Eigen::LLT<DofMatrix> cholesky;
  DofMatrix system;
  DofVector rhs, scale;
};

// NewtonMode::kSafeguarded: step = −V|Λ|⁺Vᵀg (eigenvalues by magnitude, those below 1e-8·max|λ|
// dropped, as a redundant robot's null space must be), then backtracking until f decreases; if no
// step along it lowers f (the gradient lies in the dropped directions), the same with those
// eigenvalues floored instead of dropped, which is always a descent direction; then a unit step
// along the most negative curvature (eq. 10 and coordinate descent both stop at saddles of f).
// Equal to eq. 10 where H is positive definite and the full step lowers f, so the quadratic
// convergence near a solution is kept. H and g are taken in L-scaled joint units (prismatic
// joints divided by L), so that the relative cut-offs mean the same in any length unit, and
// joints on a limit that −g or the step pushes out leave the system (the projected Newton step,
// Bertsekas, SIAM J. Control Optim. 20(2), 1982).

// Fills `out` from H and g, the Hessian and gradient of f for joints [first, first + g.size())
// at q (the whole configuration). In kSafeguarded mode a well-conditioned positive definite
// system (Cholesky succeeds with reciprocal condition above 1e-8) takes the Newton step straight
// from its Cholesky factor, which is what the eigen-decomposition would give, at a tenth of the
// cost; the system is scaled and rid of held joints first (see NewtonMode). Allocation-free.
void newton_step(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q, int first,
                 const Eigen::Ref<const Eigen::MatrixXd>& H,
                 const Eigen::Ref<const Eigen::VectorXd>& g, NewtonMode mode,
                 NewtonSolvers& solvers, NewtonCandidates& out);

// q_out = q with joints [first, first + step size) moved and projected into the limits.
// kPseudoinverse: the whole step. kSafeguarded: the first of `step`, `descent` and `curvature`
// along which some α in 1, 1/2, …, 1/2¹⁰ brings f below f_q, or no move at all. Returns f(q_out);
// leaves ws at q_out's forward kinematics.
double take_newton_step(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& q,
                        double f_q, const NewtonCandidates& candidates, int first, NewtonMode mode,
                        Eigen::Ref<Eigen::VectorXd> q_out, Workspace& ws);

}  // namespace screwik::native
