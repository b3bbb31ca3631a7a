// Robot models as JSON files, and the built-in robots of the paper (Tables 1–2).
//
//   {"name": "example", "length_unit": "mm", "description": "optional text",
//    "joints": [{"name": "theta1", "type": "revolute", "omega": [0,0,1], "v": [0,0,0],
//                "limits": [-3.1416, 3.1416]},
//               {"name": "d2", "type": "prismatic", "v": [0,0,1], "limits": [-200, 200]}],
//    "home": [[-1,0,0,817],[0,0,1,191],[0,1,0,-6],[0,0,0,1]]}
//
// `limits` is optional (a revolute joint without limits is continuous); a revolute joint may give
// "q" (a point on its axis) instead of "v". Unknown keys, missing fields and invalid values are
// errors (ModelError) that name the source, the joint and the field.
//
// Optional: "tool" and "base", the offsets of Robot::with_tool and with_base, each
// [x, y, z, qw, qx, qy, qz] in the model's unit (w first); "home" stays the tip's M without them.
// A model with a tree (a URDF's) also gives the whole tree and the chain's ends:
//   "base_link": "base_link", "tip_link": "tool0",
//   "links": [{"name": "base_link"},
//             {"name": "shoulder_link", "offset": [0, 0, 0.089, 1, 0, 0, 0],
//              "parent_joint": {"name": "shoulder_pan_joint", "type": "revolute",
//                               "parent": "base_link", "axis": [0, 0, 1],
//                               "limits": [-6.28, 6.28]}}, …]
// Links come parents first; "offset" is the link's frame in its parent's at joint value 0 (the
// URDF joint origin); joint types are revolute, prismatic, fixed, floating and planar; "rest" is
// the value of a joint on no chain (default 0 clamped into the limits). "joints" and "home" are
// then the chain of the tree, and when given must agree with it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "screwik/robot.hpp"

namespace screwik {

// Parses a model from JSON text; `source` names it in error messages.
Robot robot_from_json_text(std::string_view text, const std::string& source = "model");
Robot load_robot_file(const std::string& path);
// The robot as JSON text in the format above (round-trips through robot_from_json_text).
std::string robot_to_json_text(const Robot& robot);
// The SHA-256 of robot_to_json_text(robot), 64 hex digits: names the robot in files made for it
// (the reachability map's settings.model_sha256).
std::string model_sha256(const Robot& robot);

// "3r", "scara", "3p", "ur5", "stanford", "wam7r": the paper's robots, lengths in mm, revolute
// joints continuous, prismatic joints within ±200 mm.
std::vector<std::string> builtin_robot_names();
// Throws ModelError listing the built-in names when `name` is not one of them.
Robot builtin_robot(const std::string& name);

// A built-in name, a path to a .json model file, or a path to a .urdf file (urdf.hpp). For a URDF,
// `base_link` and `tip_link` name the chain; empty means the root link and the one leaf link below
// it. Giving a base or tip link for a built-in robot or a .json file is an error.
Robot load_robot(const std::string& name_or_path, const std::string& base_link,
                 const std::string& tip_link);
// load_robot(name_or_path, "", "").
Robot load_robot(const std::string& name_or_path);

}  // namespace screwik
