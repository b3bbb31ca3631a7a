// Random robots, configurations and targets for property tests, from a seeded generator.
#pragma once

#include <Eigen/Core>
#include <random>

#include "screwik/goal.hpp"
#include "screwik/robot.hpp"

namespace screwik::test {

struct RandomChainOptions {
  int min_dof = 2;
  int max_dof = 8;
  double prismatic_probability = 0.3;
  // Probability that a joint repeats the previous joint's axis direction (revolute: parallel or
  // anti-parallel, through another point; prismatic: another direction not perpendicular to it).
  double repeat_probability = 0.35;
  double length = 500.0;  // lengths of the chain, in model units
  bool limits = true;     // prismatic joints always get ±length limits; revolute ones sometimes
};

// A valid chain mixing revolute and prismatic joints, including consecutive parallel revolute
// joints and consecutive, non-perpendicular prismatic joints.
Robot random_chain(std::mt19937_64& rng, const RandomChainOptions& options = {});

// Θ uniformly within the limits; revolute joints without limits in (−π, π].
Eigen::VectorXd random_configuration(const Robot& robot, std::mt19937_64& rng);

// Half the time (even `sample`) a reachable target, FK of a random configuration; otherwise an
// arbitrary pose within the model's reach (a random rotation, a position within ±L per axis), so
// that both small and large residuals are covered.
Eigen::Matrix4d random_target(const Robot& robot, std::mt19937_64& rng, int sample);

// A goal of `kind` from random_target(robot, rng, sample): its pose, position or rotation; an axis
// goal takes a random unit tool axis a and, for a reachable target, the direction R a it has
// there, else a random unit direction. A bounded goal takes, per component, a bound of 0, +inf or
// up to 0.2 L (position) or 0.5 rad, a weighted goal weights of 0 or 0.1–3, not all free, in the
// tool frame for samples 0, 1 mod 4 and the base frame otherwise.
Goal random_goal(GoalKind kind, const Robot& robot, std::mt19937_64& rng, int sample);
// A unit vector uniform on the sphere.
Eigen::Vector3d random_unit_vector(std::mt19937_64& rng);
// A random rotation (uniform on SO(3)).
Eigen::Matrix3d random_rotation(std::mt19937_64& rng);

}  // namespace screwik::test
