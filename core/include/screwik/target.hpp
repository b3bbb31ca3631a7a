// A target of a batch of solves: a pose, or another goal, and, optionally, the initial guess Θ₀
// to start from.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "screwik/goal.hpp"

namespace screwik {

struct Target {
  Eigen::Matrix4d pose;  // in SE(3); with a goal, the goal's pose (Goal::pose())
  std::optional<Eigen::VectorXd> seed;
  std::optional<Goal> goal;  // unset: the full pose

  // The goal to solve for: `goal`, or the full pose.
  Goal goal_to_reach() const { return goal ? *goal : Goal::pose(pose); }
};

}  // namespace screwik
