// Joint configurations drawn uniformly within the limits (revolute joints without limits in
// (−π, π], prismatic joints without limits in ±L), from a small portable generator
// (SplitMix64), so the same seed gives the same configurations on every platform and standard
// library — the Solver's restarts and the apps' random targets depend on that.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "screwik/robot.hpp"

namespace screwik {

class ConfigurationSampler {
 public:
  explicit ConfigurationSampler(std::uint64_t seed) : state_(seed) {}

  // A number in [0, 1).
  double uniform();
  // Fills q (robot.dof() entries) with the next configuration.
  void sample(const Robot& robot, Eigen::Ref<Eigen::VectorXd> q);
  Eigen::VectorXd sample(const Robot& robot);
  // Fills q with the next configuration within `radius` of `centre` as well (|q_i − centre_i| ≤
  // radius_i, continuous joints modulo 2π and wrapped to (−π, π]; an infinite radius leaves the
  // joint's whole range), drawing as many numbers as sample() does. A centre outside a joint's
  // range gives the nearest end of it.
  void sample_near(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& centre,
                   const Eigen::Ref<const Eigen::VectorXd>& radius, Eigen::Ref<Eigen::VectorXd> q);

 private:
  std::uint64_t state_;
};

}  // namespace screwik
