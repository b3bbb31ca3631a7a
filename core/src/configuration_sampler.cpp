#include "screwik/configuration_sampler.hpp"

#include <algorithm>

#include "screwik/joint_configuration.hpp"

namespace screwik {
namespace {
constexpr double kPi = 3.14159265358979323846;

// The range sample() draws joint i from.
void joint_range(const Robot& robot, int i, double& lo, double& hi) {
  const Joint& j = robot.joint(i);
  lo = -kPi;
  hi = kPi;
  if (j.has_limits) {
    lo = j.lower;
    hi = j.upper;
  } else if (j.is_prismatic()) {
    lo = -robot.length_scale();
    hi = robot.length_scale();
  }
}

}  // namespace

double ConfigurationSampler::uniform() {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

void ConfigurationSampler::sample(const Robot& robot, Eigen::Ref<Eigen::VectorXd> q) {
  for (int i = 0; i < robot.dof(); ++i) {
    double lo, hi;
    joint_range(robot, i, lo, hi);
    // (−π, π] for continuous joints: the upper end is reachable, the lower one is not.
    q[i] = robot.joint(i).is_continuous() ? hi - (hi - lo) * uniform() : lo + (hi - lo) * uniform();
  }
}

Eigen::VectorXd ConfigurationSampler::sample(const Robot& robot) {
  Eigen::VectorXd q(robot.dof());
  sample(robot, q);
  return q;
}

void ConfigurationSampler::sample_near(const Robot& robot,
                                       const Eigen::Ref<const Eigen::VectorXd>& centre,
                                       const Eigen::Ref<const Eigen::VectorXd>& radius,
                                       Eigen::Ref<Eigen::VectorXd> q) {
  for (int i = 0; i < robot.dof(); ++i) {
    double lo, hi;
    joint_range(robot, i, lo, hi);
    const double u = uniform();
    const double c = centre[i], r = radius[i];
    if (robot.joint(i).is_continuous()) {
      q[i] = r < kPi ? wrap_angle(c - r + 2.0 * r * u) : hi - (hi - lo) * u;
      continue;
    }
    const double near_lo = std::clamp(c - r, lo, hi), near_hi = std::clamp(c + r, lo, hi);
    q[i] = near_lo + (near_hi - near_lo) * u;
  }
}

}  // namespace screwik
