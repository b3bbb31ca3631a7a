#include "coordinate_descent.hpp"

#include <algorithm>
#include <cmath>

#include "screwik/joint_configuration.hpp"
#include "screwik/product_of_exponentials.hpp"

namespace screwik::native {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

}  // namespace

double minimize_revolute(const JointCoefficients& c, const Joint& joint, double current) {
  if (c.r1 == 0.0 && c.r2 == 0.0) return current;
  const double best = std::atan2(-c.r1, -c.r2);
  if (!joint.has_limits) return best;
  // The representative of best + 2πk inside the limits, if any.
  const double k = std::ceil((joint.lower - best) / kTwoPi);
  const double candidate = best + k * kTwoPi;
  if (candidate <= joint.upper) return candidate;
  // Otherwise the limit with the lower f: f − c = r1 sin θ + r2 cos θ.
  auto f = [&](double t) { return c.r1 * std::sin(t) + c.r2 * std::cos(t); };
  return f(joint.lower) <= f(joint.upper) ? joint.lower : joint.upper;
}

double minimize_prismatic(const JointCoefficients& c, const Joint& joint, double current) {
  if (c.r3 == 0.0) return current;  // f does not depend on the joint (an orientation goal)
  const double best = -c.r4 / c.r3;
  return joint.has_limits ? std::clamp(best, joint.lower, joint.upper) : best;
}

void coordinate_sweep(const Objective& objective, Eigen::Ref<Eigen::VectorXd> q, int first,
                      int count, Workspace& ws, std::vector<Eigen::Matrix4d>& suffix) {
  const Robot& robot = objective.robot();
  forward_kinematics(robot, q, ws);
  compute_suffixes(robot, ws, suffix);
  // Joints after the one being updated still hold their old values, so suffix[j] stays valid;
  // the prefix grows with each updated joint.
  Eigen::Matrix4d prefix = ws.prefix[static_cast<std::size_t>(first)];
  for (int j = first; j < first + count; ++j) {
    const Joint& joint = robot.joint(j);
    const JointFrame frame = joint_frame(objective, prefix, suffix[static_cast<std::size_t>(j)]);
    const JointCoefficients c = joint_coefficients(objective, j, frame);
    q[j] = joint.is_revolute() ? minimize_revolute(c, joint, q[j])
                               : minimize_prismatic(c, joint, q[j]);
    if (joint.is_continuous()) q[j] = wrap_angle(q[j]);
    prefix = prefix * exp_se3(joint.screw(), q[j]);
  }
}

}  // namespace screwik::native
