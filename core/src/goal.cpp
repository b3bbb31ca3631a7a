#include "screwik/goal.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "screwik/error.hpp"
#include "screwik/objective.hpp"

namespace screwik {
namespace {

void check_finite(const Eigen::Vector3d& v, const char* field) {
  if (!v.allFinite()) throw InputError(std::string("goal ") + field + " contains NaN or infinity");
}

void check_unit(const Eigen::Vector3d& v, const char* field) {
  check_finite(v, field);
  if (const std::string problem = unit_vector_problem(v); !problem.empty()) {
    throw InputError(std::string("goal ") + field + problem);
  }
}

}  // namespace

std::string unit_vector_problem(const Eigen::Vector3d& v) {
  if (std::abs(v.norm() - 1.0) <= kUnitVectorTolerance) return {};
  std::ostringstream out;
  out.precision(9);
  out << " must be a unit vector, its norm is " << v.norm() << " (allowed: within "
      << kUnitVectorTolerance << " of 1)";
  return out.str();
}

double goal_angle(GoalKind kind, double err_rot) {
  switch (kind) {
    case GoalKind::kPose:
    case GoalKind::kOrientation:
      return rotation_angle(err_rot);
    case GoalKind::kAxis:
      return 2.0 * std::asin(std::min(1.0, err_rot / 2.0));
    case GoalKind::kPosition:
      return 0.0;
  }
  return rotation_angle(err_rot);
}

const char* to_string(GoalKind kind) {
  switch (kind) {
    case GoalKind::kPose:
      return "pose";
    case GoalKind::kPosition:
      return "position";
    case GoalKind::kOrientation:
      return "orientation";
    case GoalKind::kAxis:
      return "axis";
  }
  return "pose";
}

std::optional<GoalKind> parse_goal_kind(std::string_view name) {
  for (GoalKind kind :
       {GoalKind::kPose, GoalKind::kPosition, GoalKind::kOrientation, GoalKind::kAxis}) {
    if (name == to_string(kind)) return kind;
  }
  return std::nullopt;
}

Goal Goal::pose(const Eigen::Matrix4d& pose) {
  check_target_pose(pose);
  return Goal(GoalKind::kPose, pose, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

Goal Goal::pose(const Eigen::Isometry3d& pose) { return Goal::pose(pose.matrix()); }

Goal Goal::position(const Eigen::Vector3d& position) {
  check_finite(position, "position");
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topRightCorner<3, 1>() = position;
  return Goal(GoalKind::kPosition, pose, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

Goal Goal::orientation(const Eigen::Matrix3d& rotation) {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() = rotation;
  check_target_pose(pose);
  return Goal(GoalKind::kOrientation, pose, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

Goal Goal::axis(const Eigen::Vector3d& position, const Eigen::Vector3d& tool_axis,
                const Eigen::Vector3d& base_direction) {
  check_finite(position, "position");
  check_unit(tool_axis, "axis");
  check_unit(base_direction, "direction");
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topRightCorner<3, 1>() = position;
  return Goal(GoalKind::kAxis, pose, tool_axis, base_direction);
}

Goal Goal::met_by(GoalKind kind, const Eigen::Matrix4d& pose, const Eigen::Vector3d& tool_axis) {
  const Eigen::Matrix3d R = pose.topLeftCorner<3, 3>();
  const Eigen::Vector3d P = pose.topRightCorner<3, 1>();
  switch (kind) {
    case GoalKind::kPose:
      return Goal::pose(pose);
    case GoalKind::kPosition:
      return Goal::position(P);
    case GoalKind::kOrientation:
      return Goal::orientation(R);
    case GoalKind::kAxis:
      check_unit(tool_axis, "axis");
      return Goal::axis(P, tool_axis, (R * tool_axis).normalized());
  }
  return Goal::pose(pose);
}

PoseError Goal::error(const Eigen::Matrix4d& pose) const {
  const double position = (pose.topRightCorner<3, 1>() - pose_.topRightCorner<3, 1>()).norm();
  switch (kind_) {
    case GoalKind::kPose:
      return screwik::pose_error(pose, pose_);
    case GoalKind::kPosition:
      return {0.0, position};
    case GoalKind::kOrientation:
      return {(pose.topLeftCorner<3, 3>() - pose_.topLeftCorner<3, 3>()).norm(), 0.0};
    case GoalKind::kAxis:
      return {(pose.topLeftCorner<3, 3>() * tool_axis_ - base_direction_).norm(), position};
  }
  return screwik::pose_error(pose, pose_);
}

}  // namespace screwik
