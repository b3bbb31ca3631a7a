// What a model is, for a person choosing a chain (`screwik info`, Python's Robot.info()): as JSON
// text,
//   {"name", "length_unit",
//    "links": [{"name", "parent_joint" (null for the root)}, …],
//    "joints": [{"name", "type", "parent", "child", "axis", "limits" (or null), "chain_index"
//                (null off the chain), "rest" (off the chain: the value it is held at)}, …],
//    "leaves": the leaf links below the base, the tips a chain can end at,
//    "notes": one line per floating or planar joint held at identity,
//    "chain": {"base", "tip", "dof", "joints", "length_scale", "lambda", "tool", "base_pose"}
//             or null when no chain was chosen}.
#pragma once

#include <string>

#include "screwik/kinematic_tree.hpp"
#include "screwik/robot.hpp"

namespace screwik {

std::string robot_info_json(const Robot& robot);
// The same without a chain ("chain": null), for a tree whose base has several leaves.
std::string tree_info_json(const std::string& name, const std::string& length_unit,
                           const KinematicTree& tree, int base_link);

}  // namespace screwik
