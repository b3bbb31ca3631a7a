// The residual form of the IK objective as a Ceres cost function: r(Θ) = (vec(R − R_e),
// √λ(P − P_e)), so that ‖r‖² is f of eq. 22, with the analytic Jacobian of
// Objective::residual_jacobian (no automatic differentiation of a copy of the kinematics).
#pragma once

#include <ceres/cost_function.h>

#include <Eigen/Core>

#include "screwik/objective.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/workspace.hpp"

namespace screwik::ceres_backend {

// One residual block of 12 residuals over one parameter block of robot.dof() joint values.
// Ceres calls Evaluate through a const pointer, but the kinematics need scratch space: the cost
// function is owned by one thread's CeresWorkspace and Ceres runs single-threaded, so the
// mutable members are never shared.
class PoseResidual final : public ceres::CostFunction {
 public:
  explicit PoseResidual(const Robot& robot);

  // The objective of the run about to start (its robot must have the same dof), evaluated until
  // unbind(): the residual refers to it only for the duration of one run.
  void bind(const Objective& objective);
  void unbind() { objective_ = nullptr; }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  // The pose error and f at the point most recently evaluated, when that point is q: the
  // iteration callback reuses them instead of running forward kinematics again.
  bool last_evaluation(const double* q, PoseError& error, double& f) const;

 private:
  const Objective* objective_ = nullptr;
  mutable Workspace kinematics_;
  mutable ResidualJacobian jacobian_;
  mutable Eigen::VectorXd last_q_;
  mutable PoseError last_error_;
  mutable double last_f_ = 0.0;
  mutable bool has_last_ = false;
};

}  // namespace screwik::ceres_backend
