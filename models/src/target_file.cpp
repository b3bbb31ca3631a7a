#include "screwik/target_file.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "located_json.hpp"
#include "screwik/error.hpp"
#include "screwik/input_file.hpp"
#include "screwik/lie_group.hpp"
#include "screwik/output_file.hpp"

namespace screwik {
namespace {

using nlohmann::json;

double finite_number(const json& value, const std::string& where) {
  if (!value.is_number()) throw InputError(where + " must be a number, got " + json_excerpt(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) throw InputError(where + " is not finite");
  return x;
}

Eigen::Matrix4d parse_pose(const json& value, const std::string& where) {
  const std::string shape = " must be a 4x4 matrix written as 4 rows of 4 numbers";
  if (!value.is_array() || value.size() != 4) throw InputError(where + shape);
  Eigen::Matrix4d pose;
  for (int r = 0; r < 4; ++r) {
    const json& row = value[static_cast<std::size_t>(r)];
    if (!row.is_array() || row.size() != 4) throw InputError(where + shape);
    for (int c = 0; c < 4; ++c) {
      pose(r, c) = finite_number(row[static_cast<std::size_t>(c)],
                                 where + "[" + std::to_string(r) + "][" + std::to_string(c) + "]");
    }
  }
  return pose;
}

Eigen::Vector3d parse_vector3(const json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 3) {
    throw InputError(where + " must be an array of 3 numbers");
  }
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    v[i] = finite_number(value[static_cast<std::size_t>(i)], where + "[" + std::to_string(i) + "]");
  }
  return v;
}

// Six per-component values [x, y, z, rx, ry, rz] of bounds (null or "inf": free) or weights.
Vector6d parse_components(const json& value, bool bounds, const std::string& where) {
  const char* shape = bounds ? " must be an array of 6 bounds [bx, by, bz, brx, bry, brz] (null or "
                               "\"inf\": free)"
                             : " must be an array of 6 weights [wx, wy, wz, wrx, wry, wrz]";
  if (!value.is_array() || value.size() != 6) throw InputError(where + shape);
  Vector6d v;
  for (std::size_t k = 0; k < 6; ++k) {
    const json& item = value[k];
    const std::string item_where = where + "[" + std::to_string(k) + "]";
    if (bounds && (item.is_null() || (item.is_string() && item.get<std::string>() == "inf"))) {
      v[static_cast<Eigen::Index>(k)] = std::numeric_limits<double>::infinity();
      continue;
    }
    const double x = finite_number(item, item_where);
    if (x < 0.0) throw InputError(item_where + " must be >= 0, got " + json_excerpt(item));
    v[static_cast<Eigen::Index>(k)] = x;
  }
  return v;
}

ErrorFrame parse_frame(const json& value, const std::string& where) {
  const std::optional<ErrorFrame> frame =
      value.is_string() ? parse_error_frame(value.get<std::string>()) : std::nullopt;
  if (!frame) throw InputError(where + " must be \"tool\" or \"base\", got " + json_excerpt(value));
  return *frame;
}

Eigen::Vector3d parse_unit_vector(const json& value, const std::string& where) {
  const Eigen::Vector3d v = parse_vector3(value, where);
  if (const std::string problem = unit_vector_problem(v); !problem.empty()) {
    throw InputError(where + problem);
  }
  return v;
}

Eigen::Matrix3d parse_rotation(const json& value, const std::string& where) {
  const std::string shape = " must be a 3x3 matrix written as 3 rows of 3 numbers";
  if (!value.is_array() || value.size() != 3) throw InputError(where + shape);
  Eigen::Matrix3d rotation;
  for (int r = 0; r < 3; ++r) {
    const json& row = value[static_cast<std::size_t>(r)];
    if (!row.is_array() || row.size() != 3) throw InputError(where + shape);
    for (int c = 0; c < 3; ++c) {
      rotation(r, c) =
          finite_number(row[static_cast<std::size_t>(c)],
                        where + "[" + std::to_string(r) + "][" + std::to_string(c) + "]");
    }
  }
  return rotation;
}

// The goal's kind from which of its fields a target has; `where` names the target.
GoalKind goal_kind_of_fields(const json& t, const std::string& where) {
  const bool pose = t.contains("pose"), position = t.contains("position"),
             rotation = t.contains("rotation"), axis = t.contains("axis"),
             direction = t.contains("direction");
  const bool bounds = t.contains("bounds"), weights = t.contains("weights");
  if (t.contains("bounds_frame") && !bounds) {
    throw InputError(where + ": field 'bounds_frame' goes with 'bounds'");
  }
  if (t.contains("weights_frame") && !weights) {
    throw InputError(where + ": field 'weights_frame' goes with 'weights'");
  }
  if ((bounds || weights) && !pose) {
    throw InputError(where + ": field '" + (bounds ? "bounds" : "weights") +
                     "' goes with 'pose' (the pose the bounded or weighted goal is around)");
  }
  if (bounds && weights) {
    throw InputError(where +
                     ": fields 'bounds' and 'weights' do not go together (a goal is bounded or "
                     "weighted)");
  }
  if (pose) {
    for (const char* field : {"position", "rotation", "axis", "direction"}) {
      if (t.contains(field)) {
        throw InputError(where + ": field '" + field +
                         "' does not go with 'pose' (a pose target is the whole pose)");
      }
    }
    return bounds ? GoalKind::kBounded : weights ? GoalKind::kWeighted : GoalKind::kPose;
  }
  if (axis || direction) {
    for (const char* field : {"position", "axis", "direction"}) {
      if (!t.contains(field)) {
        throw InputError(where + ": missing field '" + field +
                         "' (an axis target has 'position', 'axis' and 'direction')");
      }
    }
    if (rotation) {
      throw InputError(where +
                       ": field 'rotation' does not go with 'axis' (an axis target leaves the "
                       "spin about the axis free)");
    }
    return GoalKind::kAxis;
  }
  if (position && rotation) {
    throw InputError(where +
                     ": field 'rotation' does not go with a position-only target (give the full "
                     "'pose' for both)");
  }
  if (position) return GoalKind::kPosition;
  if (rotation) return GoalKind::kOrientation;
  throw InputError(where +
                   ": missing field 'pose' (or 'position', 'rotation', or 'position' with "
                   "'axis' and 'direction')");
}

Eigen::VectorXd parse_seed(const json& value, const Robot& robot, const std::string& where) {
  if (!value.is_array()) throw InputError(where + " must be an array of joint values");
  if (static_cast<int>(value.size()) != robot.dof()) {
    throw InputError(where + " has " + std::to_string(value.size()) + " values, but robot '" +
                     robot.name() + "' has " + std::to_string(robot.dof()) + " joints");
  }
  Eigen::VectorXd seed(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    seed[i] =
        finite_number(value[static_cast<std::size_t>(i)], where + "[" + std::to_string(i) + "]");
  }
  return seed;
}

json vector_json(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

json pose_json(const Eigen::Matrix4d& pose) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({pose(r, 0), pose(r, 1), pose(r, 2), pose(r, 3)});
  return rows;
}

// Bounds or weights, a free bound (+inf) written as null.
json components_json(const Vector6d& v) {
  json out = json::array();
  for (int k = 0; k < 6; ++k) {
    if (std::isinf(v[k])) {
      out.push_back(nullptr);
    } else {
      out.push_back(v[k]);
    }
  }
  return out;
}

// A target's goal fields, in the form read_target_file reads back.
json goal_to_json(const Target& target) {
  const Goal goal = target.goal_to_reach();
  switch (goal.kind()) {
    case GoalKind::kPose:
      return {{"pose", pose_json(target.pose)}};
    case GoalKind::kBounded:
      return {{"pose", pose_json(goal.pose())},
              {"bounds", components_json(goal.bounds())},
              {"bounds_frame", to_string(goal.error_frame())}};
    case GoalKind::kWeighted:
      return {{"pose", pose_json(goal.pose())},
              {"weights", components_json(goal.weights())},
              {"weights_frame", to_string(goal.error_frame())}};
    case GoalKind::kPosition:
      return {{"position", vector_json(goal.position())}};
    case GoalKind::kOrientation: {
      const Eigen::Matrix3d R = goal.rotation();
      json rotation = json::array();
      for (int r = 0; r < 3; ++r) rotation.push_back({R(r, 0), R(r, 1), R(r, 2)});
      return {{"rotation", std::move(rotation)}};
    }
    case GoalKind::kAxis:
      return {{"position", vector_json(goal.position())},
              {"axis", vector_json(goal.tool_axis())},
              {"direction", vector_json(goal.base_direction())}};
  }
  return {};
}

}  // namespace

AcceptedPose accept_target_pose(const Eigen::Matrix4d& pose, bool orthonormalize,
                                const std::string& where) {
  if (!pose.allFinite()) throw InputError(where + ": the pose contains NaN or infinity");
  if (pose.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw InputError(where + ": the last row of the pose must be [0, 0, 0, 1]");
  }
  AcceptedPose accepted{pose, 0.0};
  const Eigen::Matrix3d rotation = pose.topLeftCorner<3, 3>();
  if (orthonormalize) {
    const Eigen::Matrix3d projected = project_to_so3(rotation);
    accepted.pose.topLeftCorner<3, 3>() = projected;
    accepted.projection_distance = (projected - rotation).norm();
    return accepted;
  }
  const double error = orthonormality_error(rotation);
  if (error > kRotationTolerance || rotation.determinant() <= 0.0) {
    char message[256];
    std::snprintf(message, sizeof message,
                  ": the rotation is not in SO(3) (||R^T R - I|| = %.3g, det R = %.6g; allowed: "
                  "||R^T R - I|| <= %g and det R > 0); pass --orthonormalize to project it onto "
                  "SO(3)",
                  error, rotation.determinant(), kRotationTolerance);
    throw InputError(where + message);
  }
  return accepted;
}

TargetFile read_target_file(const std::string& path, const Robot& robot, bool orthonormalize) {
  TargetFile file;
  // Each target is read as soon as it is parsed, so that the document is never held whole.
  const auto read_target = [&](const json& t, std::size_t i) {
    const std::string where = path + ": target " + std::to_string(i + 1);
    if (!t.is_object()) throw InputError(where + " must be an object with 'pose' (and 'seed')");
    for (const auto& item : t.items()) {
      bool known = false;
      for (const char* key : {"pose", "position", "rotation", "axis", "direction", "bounds",
                              "bounds_frame", "weights", "weights_frame", "goal", "seed"}) {
        known = known || item.key() == key;
      }
      if (!known) {
        throw InputError(where + ": unknown key '" + item.key() +
                         "' (allowed: pose, position, rotation, axis, direction, bounds, "
                         "bounds_frame, weights, weights_frame, goal, seed)");
      }
    }
    const GoalKind kind = goal_kind_of_fields(t, where);
    if (t.contains("goal")) {
      const json& stated = t["goal"];
      const std::optional<GoalKind> parsed =
          stated.is_string() ? parse_goal_kind(stated.get<std::string>()) : std::nullopt;
      if (!parsed) {
        throw InputError(where +
                         ": 'goal' must be \"pose\", \"position\", \"orientation\", \"axis\", "
                         "\"bounded\" or \"weighted\", got " +
                         json_excerpt(stated));
      }
      if (*parsed != kind) {
        throw InputError(where + ": 'goal' is \"" + to_string(*parsed) +
                         "\" but the target's fields make a \"" + to_string(kind) + "\" goal");
      }
    }
    AcceptedPose accepted{Eigen::Matrix4d::Identity(), 0.0};
    if (kind == GoalKind::kPose || kind == GoalKind::kBounded || kind == GoalKind::kWeighted) {
      accepted =
          accept_target_pose(parse_pose(t["pose"], where + ": 'pose'"), orthonormalize, where);
    } else if (kind == GoalKind::kOrientation) {
      accepted.pose.topLeftCorner<3, 3>() = parse_rotation(t["rotation"], where + ": 'rotation'");
      accepted = accept_target_pose(accepted.pose, orthonormalize, where + ": 'rotation'");
    } else {
      accepted.pose.topRightCorner<3, 1>() = parse_vector3(t["position"], where + ": 'position'");
    }
    if (accepted.projection_distance > file.largest_projection) {
      file.largest_projection = accepted.projection_distance;
      file.largest_projection_target = static_cast<int>(i);
    }
    Target target{accepted.pose, std::nullopt, std::nullopt};
    if (kind == GoalKind::kPosition) {
      target.goal = Goal::position(accepted.pose.topRightCorner<3, 1>());
    } else if (kind == GoalKind::kOrientation) {
      target.goal = Goal::orientation(accepted.pose.topLeftCorner<3, 3>());
    } else if (kind == GoalKind::kBounded || kind == GoalKind::kWeighted) {
      const bool bounded = kind == GoalKind::kBounded;
      const char* field = bounded ? "bounds" : "weights";
      const std::string frame_field = std::string(field) + "_frame";
      const Vector6d components = parse_components(t[field], bounded, where + ": '" + field + "'");
      const ErrorFrame frame = t.contains(frame_field)
                                   ? parse_frame(t[frame_field], where + ": '" + frame_field + "'")
                                   : ErrorFrame::kTool;
      try {
        target.goal = bounded ? Goal::bounded(accepted.pose, components, frame)
                              : Goal::weighted(accepted.pose, components, frame);
      } catch (const InputError& e) {
        throw InputError(where + ": " + e.what());
      }
    } else if (kind == GoalKind::kAxis) {
      target.goal = Goal::axis(accepted.pose.topRightCorner<3, 1>(),
                               parse_unit_vector(t["axis"], where + ": 'axis'"),
                               parse_unit_vector(t["direction"], where + ": 'direction'"));
    }
    if (t.contains("seed")) target.seed = parse_seed(t["seed"], robot, where + ": 'seed'");
    file.targets.push_back(std::move(target));
  };
  const LocatedJson parsed = parse_located_json(read_input_file<InputError>(path, "targets file"),
                                                "targets", "target", read_target);
  if (!parsed.error.empty()) {
    throw InputError(path + ": " + (parsed.item.empty() ? "" : parsed.item + ": ") + parsed.error);
  }
  const json& doc = parsed.document;
  if (!doc.is_object() || !doc.contains("targets") || !doc["targets"].is_array()) {
    throw InputError(path +
                     ": expected {\"targets\": [{\"pose\": [[...], ...], \"seed\": [...]}]}");
  }
  for (const auto& item : doc.items()) {
    if (item.key() != "targets") {
      throw InputError(path + ": unknown key '" + item.key() + "' (allowed: targets)");
    }
  }
  if (file.targets.empty()) throw InputError(path + ": 'targets' is empty");
  return file;
}

void write_target_file(const std::string& path, const std::vector<Target>& targets) {
  json list = json::array();
  for (const Target& target : targets) {
    json item = goal_to_json(target);
    if (target.seed) item["seed"] = std::vector<double>(target.seed->begin(), target.seed->end());
    list.push_back(std::move(item));
  }
  OutputFile out(path);
  out.stream() << json{{"targets", std::move(list)}}.dump(2) << '\n';
  out.commit();
}

}  // namespace screwik
