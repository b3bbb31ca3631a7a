#include "native_workspace.hpp"

#include "screwik/error.hpp"

namespace screwik::native {

void check_native_dof(const Robot& robot, const std::string& backend) {
  if (robot.dof() > kMaxNativeDof) {
    throw InputError("backend '" + backend + "' handles at most " + std::to_string(kMaxNativeDof) +
                     " joints; robot '" + robot.name() + "' has " + std::to_string(robot.dof()));
  }
}

NativeWorkspace::NativeWorkspace(const Robot& robot)
    : BackendWorkspace(robot),
      groups(find_joint_groups(robot)),
      q(robot.dof()),
      q_best(robot.dof()),
      q_newton(robot.dof()),
      q_iccd(robot.dof()),
      gradient(robot.dof()),
      group_newton(robot.dof()),
      group_sweep(robot.dof()),
      hessian(robot.dof(), robot.dof()),
      newton_solvers(robot.dof()),
      jacobian(6, robot.dof()),
      svd(6, robot.dof(), Eigen::ComputeFullU | Eigen::ComputeThinV),
      suffix(static_cast<std::size_t>(robot.dof()), Eigen::Matrix4d::Identity()) {}

}  // namespace screwik::native
