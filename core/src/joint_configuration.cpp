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

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The scaled distance, joints that `wraps` says are periodic compared modulo 2π.
template <typename Wraps>
double distance(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& a,
                const Eigen::Ref<const Eigen::VectorXd>& b, int first, Wraps wraps) {
  const double inverse_length = 1.0 / robot.length_scale();
  double sum = 0.0;
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    const Joint& joint = robot.joint(first + static_cast<int>(k));
    double d = a[k] - b[k];
    if (wraps(joint)) {
      d = wrap_angle(d);
    } else if (joint.is_prismatic()) {
      d *= inverse_length;
    }
    sum += d * d;
  }
  return std::sqrt(sum);
}

}  // namespace

double configuration_distance(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& a,
                              const Eigen::Ref<const Eigen::VectorXd>& b, int first) {
  return distance(robot, a, b, first, [](const Joint& joint) { return joint.is_continuous(); });
}

bool spans_full_turn(const Joint& joint) {
  return joint.is_revolute() && (!joint.has_limits || joint.upper - joint.lower >= kTwoPi);
}

double solution_distance(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& a,
                         const Eigen::Ref<const Eigen::VectorXd>& b, int first) {
  return distance(robot, a, b, first, spans_full_turn);
}

void nearest_turn(const Robot& robot, Eigen::Ref<Eigen::VectorXd> q,
                  const Eigen::Ref<const Eigen::VectorXd>& reference, int first) {
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    const Joint& joint = robot.joint(first + static_cast<int>(k));
    if (!joint.has_limits || !spans_full_turn(joint)) continue;
    // q[k] shifted by whole turns to within π of the reference, then a turn either way.
    const double near = q[k] + kTwoPi * std::round((reference[k] - q[k]) / kTwoPi);
    double best = q[k];
    for (const double candidate : {near - kTwoPi, near, near + kTwoPi}) {
      if (candidate >= joint.lower && candidate <= joint.upper &&
          std::abs(candidate - reference[k]) < std::abs(best - reference[k])) {
        best = candidate;
      }
    }
    q[k] = best;
  }
}

void unwrap_toward(const Robot& robot, Eigen::Ref<Eigen::VectorXd> q,
                   const Eigen::Ref<const Eigen::VectorXd>& reference, int first) {
  nearest_turn(robot, q, reference, first);
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    if (robot.joint(first + static_cast<int>(k)).is_continuous()) {
      q[k] += kTwoPi * std::round((reference[k] - q[k]) / kTwoPi);
    }
  }
}

}  // namespace screwik
