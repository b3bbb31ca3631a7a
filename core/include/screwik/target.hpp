// A target of a batch of solves: a pose and, optionally, the initial guess Θ₀ to start from.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace screwik {

struct Target {
  Eigen::Matrix4d pose;  // in SE(3)
  std::optional<Eigen::VectorXd> seed;
};

}  // namespace screwik
