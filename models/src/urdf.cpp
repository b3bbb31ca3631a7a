#include "screwik/urdf.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "screwik/error.hpp"
#include "screwik/input_file.hpp"

namespace screwik {
namespace {

// urdfdom says why it rejects a model only through console_bridge (printing to stderr by default)
// and returns null; while installed, this handler collects those messages for the ModelError.
class UrdfdomErrors : public console_bridge::OutputHandler {
 public:
  UrdfdomErrors() { console_bridge::useOutputHandler(this); }
  ~UrdfdomErrors() override { console_bridge::restorePreviousOutputHandler(); }
  UrdfdomErrors(const UrdfdomErrors&) = delete;
  UrdfdomErrors& operator=(const UrdfdomErrors&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!text_.empty()) text_ += "; ";
    text_ += text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// The offset of the first byte of `text` that is not part of a well-formed UTF-8 character, or a
// NUL byte; nullopt when there is none.
std::optional<std::size_t> invalid_utf8_at(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t length = lead == 0           ? 0
                               : lead < 0x80       ? 1
                               : (lead >> 5) == 6  ? 2
                               : (lead >> 4) == 14 ? 3
                               : (lead >> 3) == 30 ? 4
                                                   : 0;
    if (length == 0 || i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 2) return i;
    }
    i += length;
  }
  return std::nullopt;
}

// Elements nest at most this deep (<robot> is level 1): a URDF needs 4, and tinyxml parses
// nested elements by recursion, so a deeper document could overflow the stack.
constexpr int kMaxUrdfDepth = 128;

// Whether `node` (from "<?xml" to its first '>') is `<?xml` then `name="value"` pairs, the values
// without spaces, quotes, '=' or '<', then "?>". tinyxml reads the quoted values of a declaration's
// attributes, so this is the form in which its declaration ends at the first '>', as the scan below
// assumes; every declaration a URDF needs has it.
bool plain_declaration(std::string_view node) {
  std::size_t i = 5;
  const auto space = [&] {
    while (i < node.size() && std::isspace(static_cast<unsigned char>(node[i]))) ++i;
  };
  while (true) {
    space();
    if (node.substr(i) == "?>") return true;
    const std::size_t name = i;
    while (i < node.size() &&
           (std::isalnum(static_cast<unsigned char>(node[i])) || node[i] == '_' || node[i] == '-' ||
            node[i] == ':' || node[i] == '.')) {
      ++i;
    }
    if (i == name || i + 1 >= node.size() || node[i] != '=') return false;
    const char quote = node[++i];
    if (quote != '"' && quote != '\'') return false;
    for (++i; i < node.size() && node[i] != quote; ++i) {
      const char c = node[i];
      if (std::isspace(static_cast<unsigned char>(c)) || c == '"' || c == '\'' || c == '=' ||
          c == '<' || c == '>') {
        return false;
      }
    }
    if (i >= node.size()) return false;
    ++i;
    if (i < node.size() && !std::isspace(static_cast<unsigned char>(node[i])) &&
        node.substr(i) != "?>") {
      return false;
    }
  }
}

// The line of the first element of `xml` nested deeper than kMaxUrdfDepth, or nullopt; throws
// ModelError for an XML declaration that tinyxml could read past its first '>'. A scan of the tags
// alone, without recursion, for a text tinyxml is yet to parse, that splits the text into nodes as
// tinyxml does (TiXmlNode::Identify): a comment ends at "-->", a CDATA section at "]]>", an element
// ('<' and a letter, '_' or a byte of 127 or more) at the first '>' outside its quoted attribute
// values, anything else that opens with '<' (a processing instruction, a declaration, a DTD) at its
// first '>'.
std::optional<std::size_t> line_nested_too_deep(std::string_view xml, const std::string& source) {
  int depth = 0;
  std::size_t i = 0;
  const auto skip_past = [&](std::string_view end) {
    const std::size_t found = xml.find(end, i);
    i = found == std::string_view::npos ? xml.size() : found + end.size();
  };
  const auto line_of = [&](std::size_t at) {
    return 1 + static_cast<std::size_t>(std::count(xml.begin(), xml.begin() + at, '\n'));
  };
  const auto starts_element = [](char c) {
    const auto byte = static_cast<unsigned char>(c);
    return std::isalpha(byte) || c == '_' || byte >= 127;
  };
  while ((i = xml.find('<', i)) != std::string_view::npos) {
    const std::string_view rest = xml.substr(i);
    if (rest.starts_with("<!--")) {
      skip_past("-->");
    } else if (rest.starts_with("<![CDATA[")) {
      skip_past("]]>");
    } else if (rest.starts_with("</")) {
      if (depth > 0) --depth;  // outside every element, tinyxml reads "</…>" as an unknown node
      skip_past(">");
    } else if (rest.size() > 1 && starts_element(rest[1])) {
      const std::size_t start = i;
      char quote = 0;
      for (++i; i < xml.size() && (quote != 0 || xml[i] != '>'); ++i) {
        if (quote != 0 && xml[i] == quote) {
          quote = 0;
        } else if (quote == 0 && (xml[i] == '"' || xml[i] == '\'')) {
          quote = xml[i];
        }
      }
      if (++depth > kMaxUrdfDepth) return line_of(start);
      if (i < xml.size() && xml[i - 1] == '/') --depth;  // an empty element: <a/>
      if (i < xml.size()) ++i;
    } else {
      const std::size_t start = i;
      skip_past(">");
      const std::string_view node = xml.substr(start, i - start);
      if (node.size() >= 6 && node[1] == '?' && (node[2] | 0x20) == 'x' &&
          (node[3] | 0x20) == 'm' && (node[4] | 0x20) == 'l' && !plain_declaration(node)) {
        throw ModelError(source + ": the XML declaration at line " +
                         std::to_string(line_of(start)) +
                         " is not of the form <?xml name=\"value\" …?>");
      }
    }
  }
  return std::nullopt;
}

class UrdfChain {
 public:
  UrdfChain(std::string_view xml, std::string source) : source_(std::move(source)) {
    // tinyxml trusts UTF-8 lead bytes to say how long a character is, and reads past the end of
    // the text when the last one is cut short: check the encoding first.
    if (const std::optional<std::size_t> bad = invalid_utf8_at(xml)) {
      fail("not valid UTF-8 text (byte " + std::to_string(*bad + 1) + "): a URDF is an XML file");
    }
    if (const std::optional<std::size_t> line = line_nested_too_deep(xml, source_)) {
      fail("the element at line " + std::to_string(*line) + " is nested deeper than " +
           std::to_string(kMaxUrdfDepth) + " levels (the most allowed)");
    }
    const std::string text(xml);
    // urdfdom reports malformed XML as tinyxml's bare description; say where it is.
    TiXmlDocument document;
    document.Parse(text.c_str());
    if (document.Error()) {
      // tinyxml has no location for an error at the end of the input (row 0).
      const std::string at = document.ErrorRow() > 0
                                 ? " at line " + std::to_string(document.ErrorRow()) + ", column " +
                                       std::to_string(document.ErrorCol())
                                 : "";
      fail("malformed XML" + at + ": " + document.ErrorDesc());
    }
    reject_joint_cycles(document);
    // The console_bridge handler is process-wide: one parse at a time.
    static std::mutex parse_mutex;
    const std::lock_guard<std::mutex> lock(parse_mutex);
    UrdfdomErrors errors;  // written to by urdfdom during the parse
    try {
      model_ = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      fail(std::string("not a valid URDF model: ") + e.what());
    }
    if (!model_) {
      fail("not a valid URDF model" + (errors.text().empty() ? "" : ": " + errors.text()));
    }
  }

  Robot to_robot(const std::string& base_link, const std::string& tip_link) const {
    const std::string name = model_->getName().empty() ? source_ : model_->getName();
    try {
      Robot robot(name, tree(), base_link, tip_link, "m");
      for (int i = 0; i < robot.dof(); ++i) {
        const urdf::JointConstSharedPtr j = model_->getJoint(robot.joint(i).name);
        if (j->mimic) {
          const std::vector<std::string>& links = robot.link_names();
          fail("joint '" + j->name + "' mimics joint '" + j->mimic->joint_name +
               "': mimic joints are not supported on the chain from '" +
               links[static_cast<std::size_t>(robot.base_link())] + "' to '" +
               links[static_cast<std::size_t>(robot.tip_link())] + "'");
        }
      }
      return robot;
    } catch (const ModelError& e) {
      if (std::string_view(e.what()).starts_with(source_ + ": ")) throw;
      fail(e.what());
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw ModelError(source_ + ": " + what); }

  // urdfdom links every joint's child below its parent before it looks for the root, so on a
  // cycle of joints (a → b → a) its links own each other and leak when it gives up. A cycle is
  // rejected here, from the XML, before urdfdom sees the model.
  struct JointEdge {
    std::string joint, child;
  };
  using JointEdges = std::map<std::string, std::vector<JointEdge>>;  // by parent link
  using Walk = std::vector<std::pair<std::string, std::size_t>>;     // link, next edge to follow

  void reject_joint_cycles(const TiXmlDocument& document) const {
    const TiXmlElement* robot = document.FirstChildElement("robot");
    if (!robot) return;  // urdfdom says what is missing
    JointEdges children;
    for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint")) {
      const TiXmlElement* parent = j->FirstChildElement("parent");
      const TiXmlElement* child = j->FirstChildElement("child");
      const char* parent_link = parent ? parent->Attribute("link") : nullptr;
      const char* child_link = child ? child->Attribute("link") : nullptr;
      if (!parent_link || !child_link) continue;  // urdfdom names the joint
      const char* name = j->Attribute("name");
      children[parent_link].push_back({name ? name : "", child_link});
    }
    // Depth-first, without recursion (a chain may be long).
    std::map<std::string, bool> done;  // true once every link below it has been visited
    for (const auto& entry : children) {
      const std::string& start = entry.first;
      if (done[start]) continue;
      Walk path{{start, 0}};
      std::map<std::string, bool> on_path{{start, true}};
      while (!path.empty()) {
        auto& [link, next] = path.back();
        const std::vector<JointEdge>& edges = children[link];
        if (next == edges.size()) {
          done[link] = true;
          on_path[link] = false;
          path.pop_back();
          continue;
        }
        const JointEdge& edge = edges[next++];
        if (on_path[edge.child]) fail(cycle_text(children, path, edge));
        if (!done[edge.child]) {
          path.emplace_back(edge.child, 0);
          on_path[edge.child] = true;
        }
      }
    }
  }

  // "link 'a' -> joint 'ab' -> link 'b' -> joint 'ba' -> link 'a'", where `closing` re-enters
  // the walk `path`.
  static std::string cycle_text(const JointEdges& children, const Walk& path,
                                const JointEdge& closing) {
    std::string text;
    bool in_cycle = false;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const std::string& link = path[i].first;
      in_cycle = in_cycle || link == closing.child;
      if (!in_cycle) continue;
      const JointEdge& taken =
          i + 1 < path.size() ? children.at(link)[path[i].second - 1] : closing;
      text += "link '" + link + "' -> joint '" + taken.joint + "' -> ";
    }
    return "the joints form a cycle (" + text + "link '" + closing.child +
           "'): a URDF's links must form a tree";
  }

 public:
  // Every link, parents before children (depth first from the root), and every joint.
  KinematicTree tree() const {
    KinematicTree tree;
    std::vector<std::pair<urdf::LinkConstSharedPtr, int>> pending{{model_->getRoot(), -1}};
    while (!pending.empty()) {
      const auto [l, parent_joint] = pending.back();
      pending.pop_back();
      const int index = static_cast<int>(tree.links.size());
      tree.links.push_back({l->name, parent_joint});
      if (parent_joint >= 0) tree.joints[static_cast<std::size_t>(parent_joint)].child_link = index;
      for (auto j = l->child_joints.rbegin(); j != l->child_joints.rend(); ++j) {
        tree.joints.push_back(tree_joint(**j, index));
        pending.emplace_back(model_->getLink((*j)->child_link_name),
                             static_cast<int>(tree.joints.size()) - 1);
      }
    }
    return tree;
  }

 private:
  TreeJoint tree_joint(const urdf::Joint& j, int parent_link) const {
    TreeJoint joint;
    joint.name = j.name;
    joint.parent_link = parent_link;
    const Eigen::Isometry3d origin = origin_of(j);
    const urdf::Pose& pose = j.parent_to_joint_origin_transform;
    double x, y, z, w;
    pose.rotation.getQuaternion(x, y, z, w);
    joint.origin << origin.translation(), w, x, y, z;
    switch (j.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        joint.type = TreeJointType::kRevolute;
        break;
      case urdf::Joint::PRISMATIC:
        joint.type = TreeJointType::kPrismatic;
        break;
      case urdf::Joint::FLOATING:
        joint.type = TreeJointType::kFloating;
        break;
      case urdf::Joint::PLANAR:
        joint.type = TreeJointType::kPlanar;
        break;
      default:
        joint.type = TreeJointType::kFixed;
    }
    if (joint.is_movable()) joint.axis = unit_axis_of(j);
    // urdfdom requires <limit> for revolute and prismatic joints; "continuous" joints turn
    // freely even when they state effort and velocity limits.
    if (joint.is_movable() && j.type != urdf::Joint::CONTINUOUS && j.limits) {
      joint.has_limits = true;
      joint.lower = j.limits->lower;
      joint.upper = j.limits->upper;
    }
    return joint;
  }

  Eigen::Isometry3d origin_of(const urdf::Joint& j) const {
    const urdf::Pose& pose = j.parent_to_joint_origin_transform;
    double x, y, z, w;
    pose.rotation.getQuaternion(x, y, z, w);
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    origin.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
    origin.translation() << pose.position.x, pose.position.y, pose.position.z;
    if (!origin.matrix().allFinite()) {
      fail("joint '" + j.name + "': <origin> contains NaN or infinity");
    }
    return origin;
  }

  Eigen::Vector3d unit_axis_of(const urdf::Joint& j) const {
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (!axis.allFinite() || axis.norm() < 1e-12) {
      std::ostringstream out;
      out << "joint '" << j.name << "': <axis xyz> [" << axis.x() << ", " << axis.y() << ", "
          << axis.z() << "] is not a direction";
      fail(out.str());
    }
    return axis.normalized();
  }

  std::string source_;
  urdf::ModelInterfaceSharedPtr model_;
};

}  // namespace

Robot robot_from_urdf_text(std::string_view xml, const std::string& base_link,
                           const std::string& tip_link, const std::string& source) {
  return UrdfChain(xml, source).to_robot(base_link, tip_link);
}

Robot load_urdf(const std::string& path, const std::string& base_link,
                const std::string& tip_link) {
  return robot_from_urdf_text(read_input_file<ModelError>(path, "URDF file"), base_link, tip_link,
                              path);
}

KinematicTree load_urdf_tree(const std::string& path) {
  return UrdfChain(read_input_file<ModelError>(path, "URDF file"), path).tree();
}

bool urdf_support_built() { return true; }

}  // namespace screwik
