// The Newton step of eq. 10, Θ ← Θ − pinv(H)∇f, on the whole Hessian or on a group's block.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "fixed_capacity.hpp"
#include "screwik/objective.hpp"

namespace screwik::niccd {

// How a Newton step treats a Hessian that is not positive definite.
enum class NewtonMode {
  // Eq. 10 as printed: step = −pinv(H) g, taken whole.
  kPseudoinverse,
  // step = −V|Λ|⁺Vᵀg (eigenvalues by magnitude, those below 1e-8·max|λ| dropped, as a redundant
  // robot's null space must be), then backtracking until f decreases; if no step along it lowers
  // f (the gradient lies in the dropped directions), the same with those eigenvalues floored
  // instead of dropped, which is always a descent direction; then a unit step along the most
  // negative curvature (eq. 10 and coordinate descent both stop at saddles of f). Equal to
  // eq. 10 where H is positive definite and the full step lowers f, so the quadratic convergence
  // near a solution is kept. Two more departures, measured on 300 random 5–8-joint mixed chains
  // with limits (tests/support/random_robots.hpp, std::mt19937_64(31)), one 100-iteration NICCD
  // run each from the nominal seed, tol_rot 1e-5, tol_pos 0.01 mm: 194 converged without either,
  // 201 with the first alone, 207 with the second alone, 221 with both; the failures that ended
  // where the projected gradient (L-scaled) is above 1e-6, i.e. still creeping, went from 65 to 0.
  //  - H and g are taken in L-scaled joint units (prismatic joints divided by L), so that the
  //    relative cut-offs above mean the same whatever the length unit: in mm the prismatic
  //    curvatures (2λ ≈ 1e-6 on the diagonal, less in H's smallest eigenvalues) fell under
  //    1e-8·max|λ|, their steps were dropped as "null space", and NICCD crept on by ICCD passes.
  //  - Joints on a limit that −g, or the step itself, pushes out leave the system: the projected
  //    Newton step (Bertsekas, SIAM J. Control Optim. 20(2), 1982). Solved for with the others
  //    and clamped afterwards, they leave the free joints a coupled step that barely moves them
  //    (on one chain f fell by 5e-5 relative per iteration, from 3.9e-4, for 90 iterations).
  kSafeguarded,
};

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

// Whether a move along `direction` from q takes the joint out of its limits (q sits on one).
bool leaves_limits(const Joint& joint, double q, double direction);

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

// ‖v‖ with prismatic components divided by L (v holds joints [first, first + v.size())).
double scaled_norm(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& v, int first = 0);

// ‖a − b‖ with prismatic components divided by the length scale L, so that radians and lengths
// weigh alike and the measure does not depend on the model's unit.
double configuration_distance(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& a,
                              const Eigen::Ref<const Eigen::VectorXd>& b, int first = 0);

// Wraps continuous joints and clamps limited joints (the projection after a Newton step).
void project_to_limits(const Robot& robot, Eigen::Ref<Eigen::VectorXd> q, int first = 0);

}  // namespace screwik::niccd
