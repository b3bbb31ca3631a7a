// What a solve asks of the tool: the full pose (the paper's objective), a position with any
// orientation, an orientation at any position, or a position with a tool axis pointing along a
// base direction, free to spin about it. docs/goals.md has each goal's objective and measures.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>

#include "screwik/pose_error.hpp"

namespace screwik {

enum class GoalKind { kPose, kPosition, kOrientation, kAxis };
// "pose", "position", "orientation", "axis".
const char* to_string(GoalKind kind);
// The kind of one of those names; nullopt for any other text.
std::optional<GoalKind> parse_goal_kind(std::string_view name);

// A goal's rotation measure err_rot as an angle in radians: for pose and orientation goals the
// angle between R and R_e (rotation_angle), for an axis goal the angle between R a and d
// (err_rot = ‖R a − d‖ = 2 sin(φ/2)), for a position goal 0.
double goal_angle(GoalKind kind, double err_rot);

// An axis or direction is a unit vector when |‖v‖ − 1| is within this bound.
inline constexpr double kUnitVectorTolerance = 1e-6;
// Empty for a unit vector, else " must be a unit vector, its norm is … (allowed: …)", to follow
// the name of the field.
std::string unit_vector_problem(const Eigen::Vector3d& v);

// A goal, built in one line from what the planner holds. Every factory throws InputError, naming
// the field, for a non-finite value, a pose or rotation that is not a rigid transform (as
// check_target_pose, objective.hpp) or an axis or direction that is not a unit vector.
class Goal {
 public:
  static Goal pose(const Eigen::Matrix4d& pose);
  static Goal pose(const Eigen::Isometry3d& pose);
  static Goal position(const Eigen::Vector3d& position);
  static Goal orientation(const Eigen::Matrix3d& rotation);
  // The tool-frame axis `tool_axis` along the base-frame `base_direction`, the tool point at
  // `position`.
  static Goal axis(const Eigen::Vector3d& position, const Eigen::Vector3d& tool_axis,
                   const Eigen::Vector3d& base_direction);
  // The goal of `kind` that a tool at `pose` meets (an axis goal: `tool_axis` along R·tool_axis),
  // as random reachable targets make them.
  static Goal met_by(GoalKind kind, const Eigen::Matrix4d& pose,
                     const Eigen::Vector3d& tool_axis = Eigen::Vector3d::UnitZ());

  GoalKind kind() const { return kind_; }
  // The pose the goal's fields describe: rotation R_e (identity where the goal has none) and
  // position P_e (zero where it has none).
  const Eigen::Matrix4d& pose() const { return pose_; }
  Eigen::Matrix3d rotation() const { return pose_.topLeftCorner<3, 3>(); }
  Eigen::Vector3d position() const { return pose_.topRightCorner<3, 1>(); }
  // Of an axis goal (unit vectors; zero for the other kinds).
  const Eigen::Vector3d& tool_axis() const { return tool_axis_; }
  const Eigen::Vector3d& base_direction() const { return base_direction_; }
  bool constrains_position() const { return kind_ != GoalKind::kOrientation; }
  bool constrains_rotation() const { return kind_ != GoalKind::kPosition; }

  // The goal's own error measures of a tool at `pose` (the convergence test compares them with
  // tol_rot and tol_pos):
  //   pose:        eq. 77, rotation = ‖R − R_e‖_F, position = ‖P − P_e‖;
  //   position:    rotation = 0, position = ‖P − P_e‖;
  //   orientation: rotation = ‖R − R_e‖_F, position = 0;
  //   axis:        rotation = ‖R a − d‖ (2 sin(φ/2), φ the angle between R a and d),
  //                position = ‖P − P_e‖.
  PoseError error(const Eigen::Matrix4d& pose) const;

 private:
  Goal(GoalKind kind, const Eigen::Matrix4d& pose, const Eigen::Vector3d& tool_axis,
       const Eigen::Vector3d& base_direction)
      : kind_(kind), pose_(pose), tool_axis_(tool_axis), base_direction_(base_direction) {}

  GoalKind kind_;
  Eigen::Matrix4d pose_;
  Eigen::Vector3d tool_axis_, base_direction_;
};

}  // namespace screwik
