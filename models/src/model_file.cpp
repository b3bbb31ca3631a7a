#include "screwik/model_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "builtin_robots.hpp"
#include "located_json.hpp"
#include "screwik/error.hpp"
#include "screwik/input_file.hpp"
#include "screwik/urdf.hpp"

namespace screwik {
namespace {

using nlohmann::json;

// Case-insensitive, so that "ARM.URDF" is a URDF too.
bool has_extension(const std::string& path, std::string_view extension) {
  if (path.size() < extension.size()) return false;
  const std::string_view tail = std::string_view(path).substr(path.size() - extension.size());
  return std::equal(tail.begin(), tail.end(), extension.begin(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == b;
  });
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw ModelError(source_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }

  void allow_only(const json& object, const std::string& where,
                  std::initializer_list<const char*> keys) const {
    for (const auto& item : object.items()) {
      bool known = false;
      for (const char* k : keys) known = known || item.key() == k;
      if (!known) {
        std::string allowed;
        for (const char* k : keys) allowed += std::string(allowed.empty() ? "" : ", ") + k;
        fail(where, "unknown key '" + item.key() + "' (allowed: " + allowed + ")");
      }
    }
  }

  const json& field(const json& object, const std::string& where, const char* key) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(where, std::string("missing field '") + key + "'");
    return *it;
  }

  double number(const json& value, const std::string& where, const std::string& what) const {
    if (!value.is_number()) fail(where, what + " must be a number, got " + json_excerpt(value));
    const double x = value.get<double>();
    if (!std::isfinite(x)) fail(where, what + " is not finite");
    return x;
  }

  Eigen::Vector3d vector3(const json& value, const std::string& where, const char* key) const {
    if (!value.is_array() || value.size() != 3) {
      fail(where,
           std::string("'") + key + "' must be an array of 3 numbers, got " + json_excerpt(value));
    }
    Eigen::Vector3d x;
    for (int i = 0; i < 3; ++i) x[i] = number(value[i], where, std::string("'") + key + "'");
    return x;
  }

  std::string text(const json& value, const std::string& where, const char* key) const {
    if (!value.is_string()) fail(where, std::string("'") + key + "' must be a string");
    return value.get<std::string>();
  }

 private:
  std::string source_;
};

Joint parse_joint(const Reader& reader, const json& j, std::size_t index) {
  std::string where = "joint " + std::to_string(index + 1);
  if (!j.is_object()) reader.fail(where, "must be an object");
  Joint joint;
  if (j.contains("name")) {
    joint.name = reader.text(j["name"], where, "name");
    where += " ('" + joint.name + "')";
  } else {
    joint.name = "joint" + std::to_string(index + 1);
  }
  reader.allow_only(j, where, {"name", "type", "omega", "v", "q", "limits"});
  const std::string type = reader.text(reader.field(j, where, "type"), where, "type");
  if (type == "revolute") {
    joint.type = JointType::kRevolute;
    joint.omega = reader.vector3(reader.field(j, where, "omega"), where, "omega");
    const bool has_v = j.contains("v"), has_q = j.contains("q");
    if (has_v == has_q) reader.fail(where, "a revolute joint needs exactly one of 'v' and 'q'");
    if (has_v) {
      joint.v = reader.vector3(j["v"], where, "v");
    } else {
      joint.v = -joint.omega.cross(reader.vector3(j["q"], where, "q"));  // eq. 4
    }
  } else if (type == "prismatic") {
    joint.type = JointType::kPrismatic;
    if (j.contains("q")) reader.fail(where, "'q' is for revolute joints only");
    if (j.contains("omega")) {
      const Eigen::Vector3d w = reader.vector3(j["omega"], where, "omega");
      if (w.norm() != 0.0) reader.fail(where, "a prismatic joint has omega = [0, 0, 0]");
    }
    joint.v = reader.vector3(reader.field(j, where, "v"), where, "v");
  } else {
    reader.fail(where, "unknown joint type '" + type + "' (allowed: revolute, prismatic)");
  }
  if (j.contains("limits")) {
    const json& limits = j["limits"];
    if (!limits.is_array() || limits.size() != 2) {
      reader.fail(where, "'limits' must be [lower, upper], got " + json_excerpt(limits));
    }
    joint.with_limits(reader.number(limits[0], where, "lower limit"),
                      reader.number(limits[1], where, "upper limit"));
  }
  return joint;
}

}  // namespace

Robot robot_from_json_text(std::string_view text, const std::string& source) {
  const Reader reader(source);
  LocatedJson parsed = parse_located_json(text, "joints", "joint");
  if (!parsed.error.empty()) reader.fail(parsed.item, parsed.error);
  const json& doc = parsed.document;
  if (!doc.is_object()) reader.fail("", "a model is a JSON object");
  reader.allow_only(doc, "", {"name", "description", "length_unit", "joints", "home"});
  const std::string name = doc.contains("name") ? reader.text(doc["name"], "", "name") : source;
  const std::string unit =
      doc.contains("length_unit") ? reader.text(doc["length_unit"], "", "length_unit") : "";
  if (doc.contains("description")) reader.text(doc["description"], "", "description");
  const json& joints_json = reader.field(doc, "", "joints");
  if (!joints_json.is_array()) reader.fail("", "'joints' must be an array");
  std::vector<Joint> joints;
  for (std::size_t i = 0; i < joints_json.size(); ++i) {
    joints.push_back(parse_joint(reader, joints_json[i], i));
  }
  const json& home_json = reader.field(doc, "", "home");
  if (!home_json.is_array() || home_json.size() != 4) {
    reader.fail("home", "must be a 4x4 matrix as 4 rows of 4 numbers");
  }
  Eigen::Matrix4d home;
  for (int r = 0; r < 4; ++r) {
    if (!home_json[r].is_array() || home_json[r].size() != 4) {
      reader.fail("home", "row " + std::to_string(r + 1) + " must have 4 numbers");
    }
    for (int c = 0; c < 4; ++c) home(r, c) = reader.number(home_json[r][c], "home", "entry");
  }
  if (joints.empty()) reader.fail("", "'joints' is empty: a robot has at least one joint");
  try {
    return Robot(name, std::move(joints), home, unit);
  } catch (const ModelError& e) {
    throw ModelError(source + ": " + e.what());
  }
}

Robot load_robot_file(const std::string& path) {
  return robot_from_json_text(read_input_file<ModelError>(path, "model file"), path);
}

std::string robot_to_json_text(const Robot& robot) {
  json doc;
  doc["name"] = robot.name();
  doc["length_unit"] = robot.length_unit();
  doc["joints"] = json::array();
  for (const Joint& j : robot.joints()) {
    json jj;
    jj["name"] = j.name;
    jj["type"] = to_string(j.type);
    if (j.is_revolute()) jj["omega"] = {j.omega.x(), j.omega.y(), j.omega.z()};
    jj["v"] = {j.v.x(), j.v.y(), j.v.z()};
    if (j.has_limits) jj["limits"] = {j.lower, j.upper};
    doc["joints"].push_back(jj);
  }
  for (int r = 0; r < 4; ++r) {
    doc["home"].push_back(
        {robot.home()(r, 0), robot.home()(r, 1), robot.home()(r, 2), robot.home()(r, 3)});
  }
  return doc.dump(2);
}

std::vector<std::string> builtin_robot_names() {
  std::vector<std::string> names;
  for (const BuiltinRobot& b : builtin_robots()) names.emplace_back(b.name);
  return names;
}

Robot builtin_robot(const std::string& name) {
  for (const BuiltinRobot& b : builtin_robots()) {
    if (name == b.name) return robot_from_json_text(b.json, "built-in robot '" + name + "'");
  }
  std::string message = "unknown robot '" + name + "'; built-in robots:";
  for (const std::string& n : builtin_robot_names()) message += " " + n;
  message += " (or give a path to a .json or .urdf model file)";
  throw ModelError(message);
}

namespace {

// Whether the file starts (after white space and a UTF-8 byte-order mark) with '<': an XML file,
// so a URDF whatever its name (".xml" is common). False for a file that cannot be opened.
bool looks_like_xml(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char c = 0;
  while (in.get(c)) {
    const auto byte = static_cast<unsigned char>(c);
    if (std::isspace(byte) || byte == 0xEF || byte == 0xBB || byte == 0xBF) continue;
    return c == '<';
  }
  return false;
}

}  // namespace

Robot load_robot(const std::string& name_or_path, const std::string& base_link,
                 const std::string& tip_link) {
  if (has_extension(name_or_path, ".urdf")) return load_urdf(name_or_path, base_link, tip_link);
  if (has_extension(name_or_path, ".xacro")) {
    throw ModelError("'" + name_or_path + "' is a xacro file: expand it first (xacro " +
                     name_or_path + " > robot.urdf) and give the .urdf file");
  }
  const bool looks_like_file =
      name_or_path.find('/') != std::string::npos || name_or_path.find('.') != std::string::npos;
  if (looks_like_file && looks_like_xml(name_or_path)) {
    return load_urdf(name_or_path, base_link, tip_link);
  }
  if (!base_link.empty() || !tip_link.empty()) {
    throw ModelError("a base or tip link was given for '" + name_or_path +
                     "', but base and tip links apply to URDF files only");
  }
  for (const BuiltinRobot& b : builtin_robots()) {
    if (name_or_path == b.name) return builtin_robot(name_or_path);
  }
  if (looks_like_file) return load_robot_file(name_or_path);
  return builtin_robot(name_or_path);
}

Robot load_robot(const std::string& name_or_path) { return load_robot(name_or_path, "", ""); }

}  // namespace screwik
