#include "screwik/goal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

constexpr GoalKind kGoalKinds[] = {GoalKind::kPose, GoalKind::kPosition, GoalKind::kOrientation,
                                   GoalKind::kAxis, GoalKind::kBounded,  GoalKind::kWeighted};
constexpr ErrorFrame kErrorFrames[] = {ErrorFrame::kTool, ErrorFrame::kBase};

// The bound of a free component of a bounded goal.
constexpr double kFree = std::numeric_limits<double>::infinity();

const char* const kComponentNames[6] = {"x", "y", "z", "rx", "ry", "rz"};

std::string component_field(const char* field, int k) {
  return std::string("goal ") + field + "[" + std::to_string(k) + "] (" + kComponentNames[k] + ")";
}

}  // namespace

const char* to_string(ErrorFrame frame) { return frame == ErrorFrame::kBase ? "base" : "tool"; }

std::optional<ErrorFrame> parse_error_frame(std::string_view name) {
  for (const ErrorFrame frame : kErrorFrames) {
    if (name == to_string(frame)) return frame;
  }
  return std::nullopt;
}

std::vector<std::string> error_frame_names() {
  std::vector<std::string> names;
  for (const ErrorFrame frame : kErrorFrames) names.emplace_back(to_string(frame));
  return names;
}

Vector6d log_pose_error(const Eigen::Matrix4d& pose, const Eigen::Matrix4d& goal,
                        ErrorFrame frame) {
  const Eigen::Matrix3d R = pose.topLeftCorner<3, 3>();
  const Eigen::Matrix3d R_e = goal.topLeftCorner<3, 3>();
  const Eigen::Vector3d dp = pose.topRightCorner<3, 1>() - goal.topRightCorner<3, 1>();
  Vector6d e;
  if (frame == ErrorFrame::kTool) {
    e.head<3>() = R_e.transpose() * dp;
    e.tail<3>() = log_so3(R_e.transpose() * R);
  } else {
    e.head<3>() = dp;
    e.tail<3>() = log_so3(R * R_e.transpose());
  }
  return e;
}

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
      return std::isnan(err_rot) ? err_rot : 2.0 * std::asin(std::min(1.0, err_rot / 2.0));
    case GoalKind::kPosition:
      return std::isnan(err_rot) ? err_rot : 0.0;
    case GoalKind::kBounded:
    case GoalKind::kWeighted:
      return rotation_angle(err_rot);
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
    case GoalKind::kBounded:
      return "bounded";
    case GoalKind::kWeighted:
      return "weighted";
  }
  return "pose";
}

std::optional<GoalKind> parse_goal_kind(std::string_view name) {
  for (const GoalKind kind : kGoalKinds) {
    if (name == to_string(kind)) return kind;
  }
  return std::nullopt;
}

std::vector<std::string> goal_kind_names() {
  std::vector<std::string> names;
  for (const GoalKind kind : kGoalKinds) names.emplace_back(to_string(kind));
  return names;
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

Goal Goal::bounded(const Eigen::Matrix4d& pose, const Vector6d& bounds, ErrorFrame frame) {
  check_target_pose(pose);
  Goal goal(GoalKind::kBounded, pose, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  for (int k = 0; k < 6; ++k) {
    if (!(bounds[k] >= 0.0)) {
      std::ostringstream out;
      out << component_field("bounds", k) << " must be >= 0 or inf (free), got " << bounds[k];
      throw InputError(out.str());
    }
  }
  if ((bounds.array() == kFree).all()) {
    throw InputError("goal bounds leave every component free (inf): nothing to solve for");
  }
  goal.components_ = bounds;
  goal.frame_ = frame;
  return goal;
}

Goal Goal::weighted(const Eigen::Matrix4d& pose, const Vector6d& weights, ErrorFrame frame) {
  check_target_pose(pose);
  Goal goal(GoalKind::kWeighted, pose, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  for (int k = 0; k < 6; ++k) {
    if (!(weights[k] >= 0.0) || !std::isfinite(weights[k])) {
      std::ostringstream out;
      out << component_field("weights", k) << " must be a finite number >= 0, got " << weights[k];
      throw InputError(out.str());
    }
  }
  if (weights.isZero()) {
    throw InputError("goal weights are all 0: nothing to solve for");
  }
  goal.components_ = weights;
  goal.frame_ = frame;
  return goal;
}

Vector6d Goal::bounds() const {
  if (kind_ == GoalKind::kBounded) return components_;
  if (kind_ != GoalKind::kWeighted) return Vector6d::Zero();
  return (components_.array() == 0.0).select(kFree, Vector6d::Zero());
}

Vector6d Goal::weights() const {
  if (kind_ == GoalKind::kWeighted) return components_;
  if (kind_ != GoalKind::kBounded) return Vector6d::Ones();
  return (components_.array() == kFree).select(0.0, Vector6d::Ones());
}

bool Goal::constrains_position() const {
  if (uses_log_error()) return (weights().head<3>().array() > 0.0).any();
  return kind_ != GoalKind::kOrientation;
}

bool Goal::constrains_rotation() const {
  if (uses_log_error()) return (weights().tail<3>().array() > 0.0).any();
  return kind_ != GoalKind::kPosition;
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
    case GoalKind::kBounded:
    case GoalKind::kWeighted:
      throw InputError(std::string("a '") + to_string(kind) +
                       "' goal needs its bounds or weights: use Goal::bounded or Goal::weighted");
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
    case GoalKind::kBounded:
    case GoalKind::kWeighted: {
      // A free component has an infinite bound, so no excess.
      const Vector6d e = log_pose_error(pose, pose_, frame_);
      const Vector6d excess = (e.cwiseAbs() - bounds()).cwiseMax(0.0);
      return {rotation_error_of_angle(excess.tail<3>().maxCoeff()), excess.head<3>().maxCoeff()};
    }
  }
  return screwik::pose_error(pose, pose_);
}

}  // namespace screwik
