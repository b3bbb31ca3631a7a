#include "screwik/joint_configuration.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace screwik {

double wrap_angle(double angle) {
  constexpr double kPi = std::numbers::pi;
  // Most angles are already in range, and std::remainder is slow.
  if (angle > -kPi && angle <= kPi) return angle;
  double a = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

void normalize(const Robot& robot, Eigen::Ref<Eigen::VectorXd> q, int first) {
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    const Joint& joint = robot.joint(first + static_cast<int>(k));
    if (joint.is_continuous()) {
      q[k] = wrap_angle(q[k]);
    } else if (joint.has_limits) {
      q[k] = std::clamp(q[k], joint.lower, joint.upper);
    }
  }
}

bool leaves_limits(const Joint& joint, double q, double direction) {
  return joint.has_limits &&
         ((q <= joint.lower && direction < 0.0) || (q >= joint.upper && direction > 0.0));
}

double scaled_norm(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& v, int first) {
  const double inverse_length = 1.0 / robot.length_scale();
  double sum = 0.0;
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    const double x =
        robot.joint(first + static_cast<int>(k)).is_prismatic() ? v[k] * inverse_length : v[k];
    sum += x * x;
  }
  return std::sqrt(sum);
}

double configuration_distance(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& a,
                              const Eigen::Ref<const Eigen::VectorXd>& b, int first) {
  const double inverse_length = 1.0 / robot.length_scale();
  double sum = 0.0;
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    const Joint& joint = robot.joint(first + static_cast<int>(k));
    double d = a[k] - b[k];
    if (joint.is_continuous()) {
      d = wrap_angle(d);
    } else if (joint.is_prismatic()) {
      d *= inverse_length;
    }
    sum += d * d;
  }
  return std::sqrt(sum);
}

}  // namespace screwik
