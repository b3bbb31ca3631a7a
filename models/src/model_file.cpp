#include "screwik/model_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "builtin_robots.hpp"
#include "located_json.hpp"
#include "screwik/error.hpp"
#include "screwik/input_file.hpp"
#include "screwik/urdf.hpp"
#include "sha256.hpp"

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

  PoseVector pose(const json& value, const std::string& where, const char* key) const {
    if (!value.is_array() || value.size() != 7) {
      fail(where, std::string("'") + key +
                      "' must be an array of 7 numbers [x, y, z, qw, qx, qy, qz], got " +
                      json_excerpt(value));
    }
    PoseVector p;
    for (int i = 0; i < 7; ++i) p[i] = number(value[i], where, std::string("'") + key + "'");
    try {
      pose_from_vector(p, std::string("'") + key + "'");
    } catch (const InputError& e) {
      fail(where, e.what());
    }
    return p;
  }

  std::string text(const json& value, const std::string& where, const char* key) const {
    if (!value.is_string()) fail(where, std::string("'") + key + "' must be a string");
    return value.get<std::string>();
  }

 private:
  std::string source_;
};

void parse_limits(const Reader& reader, const json& limits, const std::string& where, bool& has,
                  double& lower, double& upper) {
  if (!limits.is_array() || limits.size() != 2) {
    reader.fail(where, "'limits' must be [lower, upper], got " + json_excerpt(limits));
  }
  has = true;
  lower = reader.number(limits[0], where, "lower limit");
  upper = reader.number(limits[1], where, "upper limit");
}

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
    parse_limits(reader, j["limits"], where, joint.has_limits, joint.lower, joint.upper);
  }
  return joint;
}

// "links": [{"name": root}, {"name", "parent_joint": {"name", "type", "parent", "axis",
// "limits", "rest"}, "offset": [x, y, z, qw, qx, qy, qz]}, …], parents before children.
KinematicTree parse_tree(const Reader& reader, const json& links) {
  if (!links.is_array() || links.empty()) reader.fail("links", "must be a non-empty array");
  KinematicTree tree;
  std::map<std::string, int> index;
  for (std::size_t l = 0; l < links.size(); ++l) {
    const json& link = links[l];
    std::string where = "links[" + std::to_string(l) + "]";
    if (!link.is_object()) reader.fail(where, "must be an object");
    const std::string name = reader.text(reader.field(link, where, "name"), where, "name");
    where += " ('" + name + "')";
    if (l == 0) {
      reader.allow_only(link, where, {"name"});
      tree.links.push_back({name, -1});
      index[name] = 0;
      continue;
    }
    reader.allow_only(link, where, {"name", "parent_joint", "offset"});
    const json& j = reader.field(link, where, "parent_joint");
    if (!j.is_object()) reader.fail(where, "'parent_joint' must be an object");
    const std::string jwhere = where + ": parent_joint";
    reader.allow_only(j, jwhere, {"name", "type", "parent", "axis", "limits", "rest"});
    TreeJoint joint;
    joint.name = reader.text(reader.field(j, jwhere, "name"), jwhere, "name");
    const std::string type = reader.text(reader.field(j, jwhere, "type"), jwhere, "type");
    bool known = false;
    for (TreeJointType t :
         {TreeJointType::kRevolute, TreeJointType::kPrismatic, TreeJointType::kFixed,
          TreeJointType::kFloating, TreeJointType::kPlanar}) {
      if (type == to_string(t)) {
        joint.type = t;
        known = true;
      }
    }
    if (!known) {
      reader.fail(jwhere, "unknown joint type '" + type +
                              "' (allowed: revolute, prismatic, fixed, floating, planar)");
    }
    const std::string parent = reader.text(reader.field(j, jwhere, "parent"), jwhere, "parent");
    const auto found = index.find(parent);
    if (found == index.end()) {
      reader.fail(jwhere, "parent link '" + parent + "' is not among the links before it");
    }
    joint.parent_link = found->second;
    joint.child_link = static_cast<int>(l);
    if (j.contains("axis")) joint.axis = reader.vector3(j["axis"], jwhere, "axis");
    if (j.contains("limits")) {
      parse_limits(reader, j["limits"], jwhere, joint.has_limits, joint.lower, joint.upper);
    }
    if (j.contains("rest")) joint.rest = reader.number(j["rest"], jwhere, "'rest'");
    if (link.contains("offset")) joint.origin = reader.pose(link["offset"], where, "offset");
    index[name] = static_cast<int>(l);
    tree.links.push_back({name, static_cast<int>(tree.joints.size())});
    tree.joints.push_back(joint);
  }
  return tree;
}

constexpr const char* kTreeKeys = "'links', 'base_link' and 'tip_link'";

// The chain's "joints" and "home", when a model with "links" gives them, must be its tree's.
void check_chain_matches(const Reader& reader, const Robot& robot, const std::vector<Joint>& joints,
                         const std::optional<Eigen::Matrix4d>& home) {
  const double tolerance = 1e-9 * robot.length_scale();
  if (!joints.empty()) {
    if (joints.size() != robot.chain_joints().size()) {
      reader.fail("joints", "the chain of 'links' from '" +
                                robot.link_names()[static_cast<std::size_t>(robot.base_link())] +
                                "' has " + std::to_string(robot.dof()) + " joints, 'joints' " +
                                std::to_string(joints.size()));
    }
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const Joint& a = joints[i];
      const Joint& b = robot.chain_joints()[i];
      if (a.name != b.name || a.type != b.type || (a.omega - b.omega).norm() > 1e-9 ||
          (a.v - b.v).norm() > tolerance || a.has_limits != b.has_limits ||
          (a.has_limits && (a.lower != b.lower || a.upper != b.upper))) {
        reader.fail("joint " + std::to_string(i + 1) + " ('" + a.name + "')",
                    "differs from the chain's joint '" + b.name + "' that 'links' gives (without " +
                        kTreeKeys + ", 'joints' alone gives the chain)");
      }
    }
  }
  if (home && (*home - robot.chain_home()).norm() > tolerance) {
    reader.fail("home",
                std::string("differs from the tip link's pose that 'links' gives (without ") +
                    kTreeKeys + ", 'home' alone gives it)");
  }
}

}  // namespace

Robot robot_from_json_text(std::string_view text, const std::string& source) {
  const Reader reader(source);
  LocatedJson parsed = parse_located_json(text, "joints", "joint");
  if (!parsed.error.empty()) reader.fail(parsed.item, parsed.error);
  const json& doc = parsed.document;
  if (!doc.is_object()) reader.fail("", "a model is a JSON object");
  reader.allow_only(doc, "",
                    {"name", "description", "length_unit", "joints", "home", "links", "base_link",
                     "tip_link", "tool", "base"});
  const std::string name = doc.contains("name") ? reader.text(doc["name"], "", "name") : source;
  const std::string unit =
      doc.contains("length_unit") ? reader.text(doc["length_unit"], "", "length_unit") : "";
  if (doc.contains("description")) reader.text(doc["description"], "", "description");
  const bool tree = doc.contains("links");
  std::vector<Joint> joints;
  if (!tree || doc.contains("joints")) {
    const json& joints_json = reader.field(doc, "", "joints");
    if (!joints_json.is_array()) reader.fail("", "'joints' must be an array");
    for (std::size_t i = 0; i < joints_json.size(); ++i) {
      joints.push_back(parse_joint(reader, joints_json[i], i));
    }
  }
  std::optional<Eigen::Matrix4d> home;
  if (!tree || doc.contains("home")) {
    const json& home_json = reader.field(doc, "", "home");
    if (!home_json.is_array() || home_json.size() != 4) {
      reader.fail("home", "must be a 4x4 matrix as 4 rows of 4 numbers");
    }
    home.emplace();
    for (int r = 0; r < 4; ++r) {
      if (!home_json[r].is_array() || home_json[r].size() != 4) {
        reader.fail("home", "row " + std::to_string(r + 1) + " must have 4 numbers");
      }
      for (int c = 0; c < 4; ++c) (*home)(r, c) = reader.number(home_json[r][c], "home", "entry");
    }
  }
  if (!tree && joints.empty()) {
    reader.fail("", "'joints' is empty: a robot has at least one joint");
  }
  if (!tree && (doc.contains("base_link") || doc.contains("tip_link"))) {
    reader.fail("", "'base_link' and 'tip_link' name links of 'links', which is missing");
  }
  const auto link_name = [&](const char* key) {
    return doc.contains(key) ? reader.text(doc[key], "", key) : std::string();
  };
  try {
    Robot robot = tree ? Robot(name, parse_tree(reader, doc["links"]), link_name("base_link"),
                               link_name("tip_link"), unit)
                       : Robot(name, std::move(joints), *home, unit);
    if (tree) check_chain_matches(reader, robot, joints, home);
    if (doc.contains("tool")) robot = robot.with_tool(reader.pose(doc["tool"], "", "tool"));
    if (doc.contains("base")) robot = robot.with_base(reader.pose(doc["base"], "", "base"));
    return robot;
  } catch (const ModelError& e) {
    if (std::string_view(e.what()).starts_with(source + ": ")) throw;
    throw ModelError(source + ": " + e.what());
  }
}

Robot load_robot_file(const std::string& path) {
  return robot_from_json_text(read_input_file<ModelError>(path, "model file"), path);
}

namespace {

json pose_json(const PoseVector& p) {
  json out = json::array();
  for (int i = 0; i < 7; ++i) out.push_back(p[i]);
  return out;
}

json links_json(const Robot& robot) {
  const KinematicTree& tree = robot.tree();
  json links = json::array();
  links.push_back({{"name", tree.links.front().name}});
  for (std::size_t l = 1; l < tree.links.size(); ++l) {
    const int index = tree.links[l].parent_joint;
    const TreeJoint& j = tree.joints[static_cast<std::size_t>(index)];
    json joint;
    joint["name"] = j.name;
    joint["type"] = to_string(j.type);
    joint["parent"] = tree.links[static_cast<std::size_t>(j.parent_link)].name;
    if (j.is_movable()) joint["axis"] = {j.axis.x(), j.axis.y(), j.axis.z()};
    if (j.has_limits) joint["limits"] = {j.lower, j.upper};
    if (j.is_movable() && robot.chain_index_of(index) < 0) joint["rest"] = robot.rest_value(index);
    links.push_back(
        {{"name", tree.links[l].name}, {"parent_joint", joint}, {"offset", pose_json(j.origin)}});
  }
  return links;
}

}  // namespace

std::string robot_to_json_text(const Robot& robot) {
  json doc;
  doc["name"] = robot.name();
  doc["length_unit"] = robot.length_unit();
  if (robot.has_tree()) {
    doc["base_link"] = robot.link_names()[static_cast<std::size_t>(robot.base_link())];
    doc["tip_link"] = robot.link_names()[static_cast<std::size_t>(robot.tip_link())];
    doc["links"] = links_json(robot);
  }
  doc["joints"] = json::array();
  for (const Joint& j : robot.chain_joints()) {
    json jj;
    jj["name"] = j.name;
    jj["type"] = to_string(j.type);
    if (j.is_revolute()) jj["omega"] = {j.omega.x(), j.omega.y(), j.omega.z()};
    jj["v"] = {j.v.x(), j.v.y(), j.v.z()};
    if (j.has_limits) jj["limits"] = {j.lower, j.upper};
    doc["joints"].push_back(jj);
  }
  const Eigen::Matrix4d& M = robot.chain_home();
  for (int r = 0; r < 4; ++r) doc["home"].push_back({M(r, 0), M(r, 1), M(r, 2), M(r, 3)});
  doc["tool"] = pose_json(robot.tool());
  doc["base"] = pose_json(robot.base());
  return doc.dump(2);
}

std::string model_sha256(const Robot& robot) { return sha256_hex(robot_to_json_text(robot)); }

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
