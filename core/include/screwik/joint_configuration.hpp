// Operations on joint configurations Θ, the one place every backend and app takes them from
// (Pinocchio's joint-configuration): the representative to return, limits, distances in
// unit-free terms, and random configurations (ConfigurationSampler, configuration_sampler.hpp).
//
// Every function that takes `first` works on joints [first, first + v.size()) of the robot, so
// that a group of joints can be handled alone; it allocates nothing.
#pragma once

#include <Eigen/Core>

#include "screwik/robot.hpp"

namespace screwik {

// An angle wrapped to (−π, π].
double wrap_angle(double angle);

// The representative of q that solvers return: continuous joints wrapped to (−π, π], limited
// joints clamped into their limits.
void normalize(const Robot& robot, Eigen::Ref<Eigen::VectorXd> q, int first = 0);

// Whether a move along `direction` from q takes the joint out of its limits (q sits on one).
bool leaves_limits(const Joint& joint, double q, double direction);

// ‖v‖ of a joint-space vector with prismatic components divided by the length scale L, so that
// radians and lengths weigh alike whatever the model's unit.
double scaled_norm(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& v, int first = 0);

// The distance between a and b: the scaled_norm of their difference, continuous joints compared
// modulo 2π (their difference wrapped to (−π, π]).
double configuration_distance(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& a,
                              const Eigen::Ref<const Eigen::VectorXd>& b, int first = 0);

// Whether θ and θ + 2π are both allowed, giving the same pose: a continuous joint, or a revolute
// joint whose limits span 2π or more.
bool spans_full_turn(const Joint& joint);

// How far apart two solutions are: configuration_distance with every joint that spans a full turn
// compared modulo 2π, so that solutions a whole turn apart are one.
double solution_distance(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& a,
                         const Eigen::Ref<const Eigen::VectorXd>& b, int first = 0);

// Moves each limited joint of q that spans a full turn by whole turns to the value within its
// limits nearest `reference`, so that configuration_distance(q, reference) becomes
// solution_distance(q, reference) for such joints. Continuous joints stay wrapped to (−π, π], the
// representative every solver returns.
void nearest_turn(const Robot& robot, Eigen::Ref<Eigen::VectorXd> q,
                  const Eigen::Ref<const Eigen::VectorXd>& reference, int first = 0);

// Moves each joint of q that spans a full turn by whole turns to the value nearest `reference`:
// continuous joints without bound (so q may leave (−π, π]; a tracked path stays continuous),
// limited joints as nearest_turn does, within their limits.
void unwrap_toward(const Robot& robot, Eigen::Ref<Eigen::VectorXd> q,
                   const Eigen::Ref<const Eigen::VectorXd>& reference, int first = 0);

}  // namespace screwik
