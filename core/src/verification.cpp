#include "screwik/verification.hpp"

#include <limits>

#include "screwik/product_of_exponentials.hpp"

namespace screwik {

Verification verify(const Robot& robot, const Eigen::Matrix4d& target, const Eigen::VectorXd& q,
                    const PoseTolerance& tolerance, Workspace& ws) {
  Verification verification;
  if (q.size() != robot.dof()) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    verification.error = {kNaN, kNaN};
    return verification;
  }
  verification.within_limits = robot.within_limits(q);
  verification.error = pose_error(forward_kinematics(robot, q, ws), target);
  verification.within_tolerance =
      verification.error.rotation <= tolerance.rot && verification.error.position <= tolerance.pos;
  return verification;
}

Verification verify(const Robot& robot, const Eigen::Matrix4d& target, const Eigen::VectorXd& q,
                    const PoseTolerance& tolerance) {
  Workspace ws(robot);
  return verify(robot, target, q, tolerance, ws);
}

}  // namespace screwik
