#include "screwik/target_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "screwik/error.hpp"
#include "screwik/lie_group.hpp"

namespace screwik {
namespace {

using nlohmann::json;

double finite_number(const json& value, const std::string& where) {
  if (!value.is_number()) throw InputError(where + " must be a number, got " + value.dump());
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
  std::ifstream in(path);
  if (!in) throw InputError("cannot open targets file '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  json doc;
  try {
    doc = json::parse(text.str());
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 1e999
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object() || !doc.contains("targets") || !doc["targets"].is_array()) {
    throw InputError(path +
                     ": expected {\"targets\": [{\"pose\": [[...], ...], \"seed\": [...]}]}");
  }
  for (const auto& item : doc.items()) {
    if (item.key() != "targets") {
      throw InputError(path + ": unknown key '" + item.key() + "' (allowed: targets)");
    }
  }
  TargetFile file;
  const json& targets = doc["targets"];
  if (targets.empty()) throw InputError(path + ": 'targets' is empty");
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::string where = path + ": target " + std::to_string(i + 1);
    const json& t = targets[i];
    if (!t.is_object()) throw InputError(where + " must be an object with 'pose' (and 'seed')");
    for (const auto& item : t.items()) {
      if (item.key() != "pose" && item.key() != "seed") {
        throw InputError(where + ": unknown key '" + item.key() + "' (allowed: pose, seed)");
      }
    }
    if (!t.contains("pose")) throw InputError(where + ": missing field 'pose'");
    const AcceptedPose accepted =
        accept_target_pose(parse_pose(t["pose"], where + ": 'pose'"), orthonormalize, where);
    if (accepted.projection_distance > file.largest_projection) {
      file.largest_projection = accepted.projection_distance;
      file.largest_projection_target = static_cast<int>(i);
    }
    Target target{accepted.pose, std::nullopt, std::nullopt};
    if (t.contains("seed")) target.seed = parse_seed(t["seed"], robot, where + ": 'seed'");
    file.targets.push_back(std::move(target));
  }
  return file;
}

void write_target_file(const std::string& path, const std::vector<Target>& targets) {
  json list = json::array();
  for (const Target& target : targets) {
    json pose = json::array();
    for (int r = 0; r < 4; ++r) {
      pose.push_back({target.pose(r, 0), target.pose(r, 1), target.pose(r, 2), target.pose(r, 3)});
    }
    json item = {{"pose", std::move(pose)}};
    if (target.seed) item["seed"] = std::vector<double>(target.seed->begin(), target.seed->end());
    list.push_back(std::move(item));
  }
  std::ofstream out(path);
  if (!out) throw InputError("cannot write targets file '" + path + "'");
  out << json{{"targets", std::move(list)}}.dump(2) << '\n';
  if (!out) throw InputError("failed writing targets file '" + path + "'");
}

}  // namespace screwik
