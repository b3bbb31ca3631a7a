#include "pose_residual.hpp"

#include "screwik/product_of_exponentials.hpp"

namespace screwik::ceres_backend {

PoseResidual::PoseResidual(const Robot& robot)
    : kinematics_(robot), jacobian_(12, robot.dof()), last_q_(robot.dof()) {
  set_num_residuals(12);
  mutable_parameter_block_sizes()->push_back(robot.dof());
}

void PoseResidual::bind(const Objective& objective) {
  objective_ = &objective;
  has_last_ = false;
}

bool PoseResidual::Evaluate(double const* const* parameters, double* residuals,
                            double** jacobians) const {
  const Eigen::Index dof = last_q_.size();
  const Eigen::Map<const Eigen::VectorXd> q(parameters[0], dof);
  forward_kinematics(objective_->robot(), q, kinematics_);
  Vector12d r;
  objective_->residual(kinematics_, r);
  Eigen::Map<Vector12d> out(residuals);
  out = r;
  if (jacobians != nullptr && jacobians[0] != nullptr) {
    objective_->residual_jacobian(kinematics_, jacobian_);
    // Ceres stores Jacobians row-major.
    Eigen::Map<Eigen::Matrix<double, 12, Eigen::Dynamic, Eigen::RowMajor>>(jacobians[0], 12, dof) =
        jacobian_;
  }
  last_q_ = q;
  last_error_ = objective_->pose_error(kinematics_);
  last_f_ = r.squaredNorm();
  has_last_ = true;
  return true;
}

bool PoseResidual::last_evaluation(const double* q, PoseError& error, double& f) const {
  if (!has_last_ || Eigen::Map<const Eigen::VectorXd>(q, last_q_.size()) != last_q_) return false;
  error = last_error_;
  f = last_f_;
  return true;
}

}  // namespace screwik::ceres_backend
