#include "screwik/robot_info.hpp"

#include <nlohmann/json.hpp>
#include <vector>

namespace screwik {
namespace {

using nlohmann::ordered_json;

// chain_index(j): the joint's index on the chain, or -1.
template <typename ChainIndex>
ordered_json tree_json(const std::string& name, const std::string& length_unit,
                       const KinematicTree& tree, int base_link, ChainIndex chain_index) {
  ordered_json doc;
  doc["name"] = name;
  doc["length_unit"] = length_unit;
  doc["links"] = ordered_json::array();
  for (const Link& l : tree.links) {
    doc["links"].push_back(
        {{"name", l.name},
         {"parent_joint",
          l.parent_joint < 0
              ? ordered_json(nullptr)
              : ordered_json(tree.joints[static_cast<std::size_t>(l.parent_joint)].name)}});
  }
  doc["joints"] = ordered_json::array();
  doc["notes"] = ordered_json::array();
  for (std::size_t j = 0; j < tree.joints.size(); ++j) {
    const TreeJoint& t = tree.joints[j];
    const int index = chain_index(static_cast<int>(j));
    ordered_json joint;
    joint["name"] = t.name;
    joint["type"] = to_string(t.type);
    joint["parent"] = tree.links[static_cast<std::size_t>(t.parent_link)].name;
    joint["child"] = tree.links[static_cast<std::size_t>(t.child_link)].name;
    joint["axis"] =
        t.is_movable() ? ordered_json{t.axis.x(), t.axis.y(), t.axis.z()} : ordered_json(nullptr);
    joint["limits"] = t.has_limits ? ordered_json{t.lower, t.upper} : ordered_json(nullptr);
    joint["chain_index"] = index < 0 ? ordered_json(nullptr) : ordered_json(index);
    joint["rest"] =
        index < 0 && t.is_movable() ? ordered_json(held_value(t)) : ordered_json(nullptr);
    doc["joints"].push_back(joint);
    if (!t.is_movable() && t.type != TreeJointType::kFixed) {
      doc["notes"].push_back("joint '" + t.name + "' is " + to_string(t.type) +
                             ": held fixed at identity (it can be on no chain)");
    }
  }
  doc["leaves"] = ordered_json::array();
  for (int leaf : leaves_below(tree, base_link)) {
    doc["leaves"].push_back(tree.links[static_cast<std::size_t>(leaf)].name);
  }
  doc["chain"] = nullptr;
  return doc;
}

ordered_json pose_json(const PoseVector& p) {
  ordered_json out = ordered_json::array();
  for (int i = 0; i < 7; ++i) out.push_back(p[i]);
  return out;
}

}  // namespace

std::string robot_info_json(const Robot& robot) {
  ordered_json doc = tree_json(robot.name(), robot.length_unit(), robot.tree(), robot.base_link(),
                               [&](int j) { return robot.chain_index_of(j); });
  ordered_json joints = ordered_json::array();
  for (const Joint& j : robot.joints()) joints.push_back(j.name);
  doc["chain"] = {{"base", robot.link_names()[static_cast<std::size_t>(robot.base_link())]},
                  {"tip", robot.link_names()[static_cast<std::size_t>(robot.tip_link())]},
                  {"dof", robot.dof()},
                  {"joints", joints},
                  {"length_scale", robot.length_scale()},
                  {"lambda", robot.default_lambda()},
                  {"tool", pose_json(robot.tool())},
                  {"base_pose", pose_json(robot.base())}};
  return doc.dump(2);
}

std::string tree_info_json(const std::string& name, const std::string& length_unit,
                           const KinematicTree& tree, int base_link) {
  return tree_json(name, length_unit, tree, base_link, [](int) { return -1; }).dump(2);
}

}  // namespace screwik
