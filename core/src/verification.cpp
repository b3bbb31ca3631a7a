#include "screwik/verification.hpp"

#include <limits>

#include "screwik/product_of_exponentials.hpp"

namespace screwik {
namespace {

// `measure` maps FK(q) to the errors compared with the tolerance.
template <class Measure>
Verification verify_by(const Robot& robot, const Eigen::VectorXd& q, const PoseTolerance& tolerance,
                       Workspace& ws, Measure&& measure) {
  Verification verification;
  if (q.size() != robot.dof()) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    verification.error = {kNaN, kNaN};
    return verification;
  }
  verification.within_limits = robot.within_limits(q);
  verification.error = measure(forward_kinematics(robot, q, ws));
  verification.within_tolerance =
      verification.error.rotation <= tolerance.rot && verification.error.position <= tolerance.pos;
  return verification;
}

}  // namespace

Verification verify(const Robot& robot, const Eigen::Matrix4d& target, const Eigen::VectorXd& q,
                    const PoseTolerance& tolerance, Workspace& ws) {
  return verify_by(robot, q, tolerance, ws,
                   [&](const Eigen::Matrix4d& pose) { return pose_error(pose, target); });
}

Verification verify(const Robot& robot, const Eigen::Matrix4d& target, const Eigen::VectorXd& q,
                    const PoseTolerance& tolerance) {
  Workspace ws(robot);
  return verify(robot, target, q, tolerance, ws);
}

Verification verify(const Robot& robot, const Goal& goal, const Eigen::VectorXd& q,
                    const PoseTolerance& tolerance, Workspace& ws) {
  return verify_by(robot, q, tolerance, ws,
                   [&](const Eigen::Matrix4d& pose) { return goal.error(pose); });
}

Verification verify(const Robot& robot, const Goal& goal, const Eigen::VectorXd& q,
                    const PoseTolerance& tolerance) {
  Workspace ws(robot);
  return verify(robot, goal, q, tolerance, ws);
}

}  // namespace screwik
