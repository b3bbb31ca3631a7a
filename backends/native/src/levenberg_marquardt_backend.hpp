// "lm": Levenberg–Marquardt on the residual form of the objective, r = (vec(R − R_e),
// √λ(P − P_e)) with f = ‖r‖² (eq. 22), written for the small, zero-residual problems IK poses:
// one forward kinematics per iteration, fixed-capacity matrices, no heap.
//
// Not from the paper. It is here because a Gauss–Newton model of f, damped, is what converges
// fastest from a nearby seed (quadratically, since f = 0 at a reachable target), and because a
// solver that is fast at *failing* is what makes random restarts cheap: an attempt that stops
// making progress ends as local_minimum after a few iterations instead of running to the
// iteration limit, and the Solver moves on to the next seed.
//
// One iteration = one trial step: solve (JᵀJ + μD)δ = −Jᵀr, project Θ + δ into the limits,
// evaluate f there; accept when f decreases (μ shrinks by Nielsen's rule, and stays ≤ f so the
// last steps are Gauss–Newton's), else grow μ and try again from the same Θ. D weighs revolute
// joints by 1 and prismatic ones by 1/L², so μ has one meaning in any length unit. Joints held at a
// limit by the gradient are taken out of the step (an active set), so the remaining joints still
// get a full Gauss–Newton step.
#pragma once

#include <Eigen/Cholesky>

#include "fixed_capacity.hpp"
#include "screwik/backend_support.hpp"
#include "screwik/backends/native.hpp"
#include "screwik/objective.hpp"
#include "screwik/workspace.hpp"

namespace screwik::native {

class LevenbergMarquardtWorkspace final : public BackendWorkspace {
 public:
  explicit LevenbergMarquardtWorkspace(const Robot& robot);

  DofVector q, q_trial, step, gradient, rhs, damping;  // gradient: Jᵀr (half of ∇f)
  Vector12d residual;
  Eigen::Matrix<double, 12, Eigen::Dynamic, 0, 12, kMaxNativeDof> jacobian;
  DofMatrix normal, system;  // JᵀJ, and JᵀJ + μD with the held joints removed
  Eigen::LLT<DofMatrix> cholesky;
};

class LevenbergMarquardtBackend final : public Backend {
 public:
  LevenbergMarquardtBackend(const BackendInfo& info, const BackendOptions& options);
  void check_robot(const Robot& robot) const override;

 protected:
  std::unique_ptr<BackendWorkspace> create_workspace(const Robot& robot) const override;
  RunEnd run(const Objective& objective, const Eigen::VectorXd& seed, const RunOptions& options,
             BackendWorkspace& workspace, SolveMonitor& monitor, Eigen::VectorXd& q) const override;

 private:
  LevenbergMarquardtOptions parameters_;
};

}  // namespace screwik::native
