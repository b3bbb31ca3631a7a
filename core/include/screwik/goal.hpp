// What a solve asks of the tool: the full pose (the paper's objective), a position with any
// orientation, an orientation at any position, a position with a tool axis pointing along a
// base direction, free to spin about it, or a pose within per-component bounds or with
// per-component weights on its log-map error (TRAC-IK's bounds). docs/goals.md has each goal's
// objective and measures.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "screwik/lie_group.hpp"
#include "screwik/pose_error.hpp"

namespace screwik {

enum class GoalKind { kPose, kPosition, kOrientation, kAxis, kBounded, kWeighted };
// "pose", "position", "orientation", "axis", "bounded", "weighted".
const char* to_string(GoalKind kind);
// The kind of one of those names; nullopt for any other text.
std::optional<GoalKind> parse_goal_kind(std::string_view name);
// Every kind's name, in the order of the enum (for option checks and error messages).
std::vector<std::string> goal_kind_names();

// The frame the log-map pose error of bounded and weighted goals is written in.
enum class ErrorFrame { kTool, kBase };
// "tool", "base".
const char* to_string(ErrorFrame frame);
// The frame of one of those names; nullopt for any other text.
std::optional<ErrorFrame> parse_error_frame(std::string_view name);
// "tool", "base".
std::vector<std::string> error_frame_names();

// The log-map error of a tool at `pose` from the goal pose `goal` (R_e, P_e), position first:
//   tool frame (TRAC-IK's diffRelative): (R_eᵀ(P − P_e), log(R_eᵀ R)),
//   base frame:                          (P − P_e, log(R R_eᵀ)) = (P − P_e, R_e log(R_eᵀ R)),
// the rotation part a rotation vector of angle in [0, π] (log_so3). The components are named x, y,
// z, rx, ry, rz, in the model's length unit and radians.
Vector6d log_pose_error(const Eigen::Matrix4d& pose, const Eigen::Matrix4d& goal, ErrorFrame frame);

// A goal's rotation measure err_rot as an angle in radians: for pose and orientation goals the
// angle between R and R_e (rotation_angle), for an axis goal the angle between R a and d
// (err_rot = ‖R a − d‖ = 2 sin(φ/2)), for a bounded or weighted goal the largest rotation
// component outside its bound, for a position goal 0; NaN when err_rot is NaN (no solution).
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
  // The pose `pose` within a box: |e_k| ≤ bounds_k for each component e_k of log_pose_error(…,
  // frame) (x, y, z in the length unit, rx, ry, rz in radians), +inf leaving a component free.
  // Throws InputError for a NaN or negative bound or when every bound is +inf.
  static Goal bounded(const Eigen::Matrix4d& pose, const Vector6d& bounds,
                      ErrorFrame frame = ErrorFrame::kTool);
  // The pose `pose` with weights w_k ≥ 0 on the same components, 0 leaving a component free.
  // Throws InputError for a weight that is NaN, infinite or negative, or when every weight is 0.
  static Goal weighted(const Eigen::Matrix4d& pose, const Vector6d& weights,
                       ErrorFrame frame = ErrorFrame::kTool);

  GoalKind kind() const { return kind_; }
  // The pose the goal's fields describe: rotation R_e (identity where the goal has none) and
  // position P_e (zero where it has none).
  const Eigen::Matrix4d& pose() const { return pose_; }
  Eigen::Matrix3d rotation() const { return pose_.topLeftCorner<3, 3>(); }
  Eigen::Vector3d position() const { return pose_.topRightCorner<3, 1>(); }
  // Of an axis goal (unit vectors; zero for the other kinds).
  const Eigen::Vector3d& tool_axis() const { return tool_axis_; }
  const Eigen::Vector3d& base_direction() const { return base_direction_; }
  bool constrains_position() const;
  bool constrains_rotation() const;
  // Whether the goal is measured by log_pose_error (bounded and weighted goals).
  bool uses_log_error() const {
    return kind_ == GoalKind::kBounded || kind_ == GoalKind::kWeighted;
  }
  // Of a bounded or weighted goal (for the other kinds: bounds 0, weights 1, the tool frame).
  // Both describe each goal: a bounded goal's weights are 1 where its bound is finite and 0 where
  // it is +inf, a weighted goal's bounds 0 where its weight is > 0 and +inf where it is 0. The goal
  // stores only the one it was given.
  Vector6d bounds() const;
  Vector6d weights() const;
  ErrorFrame error_frame() const { return frame_; }

  // The goal's own error measures of a tool at `pose` (the convergence test compares them with
  // tol_rot and tol_pos):
  //   pose:        eq. 77, rotation = ‖R − R_e‖_F, position = ‖P − P_e‖;
  //   position:    rotation = 0, position = ‖P − P_e‖;
  //   orientation: rotation = ‖R − R_e‖_F, position = 0;
  //   axis:        rotation = ‖R a − d‖ (2 sin(φ/2), φ the angle between R a and d),
  //                position = ‖P − P_e‖;
  //   bounded, weighted: with the excess ρ_k = max(0, |e_k| − b_k) of each constrained component
  //                (w_k > 0), position = max ρ_k over x, y, z, rotation = the Err_R of the angle
  //                max ρ_k over rx, ry, rz (rotation_error_of_angle), so that the tolerances test
  //                every component: |e_k| ≤ b_k + tol_k, tol_k = tol_pos or
  //                rotation_angle(tol_rot).
  PoseError error(const Eigen::Matrix4d& pose) const;

 private:
  Goal(GoalKind kind, const Eigen::Matrix4d& pose, const Eigen::Vector3d& tool_axis,
       const Eigen::Vector3d& base_direction)
      : kind_(kind), pose_(pose), tool_axis_(tool_axis), base_direction_(base_direction) {}

  GoalKind kind_;
  Eigen::Matrix4d pose_;
  Eigen::Vector3d tool_axis_, base_direction_;
  Vector6d components_ = Vector6d::Zero();  // a bounded goal's bounds, a weighted goal's weights
  ErrorFrame frame_ = ErrorFrame::kTool;
};

}  // namespace screwik
