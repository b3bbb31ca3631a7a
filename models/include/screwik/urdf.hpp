// Robots from URDF files (parsed with urdfdom, which stays private to screwik::models).
//
// The chain from `base_link` down to `tip_link` becomes a product-of-exponentials model (paper
// eqs. 1–9) at the zero configuration: the joint origins are composed along the path, fixed joints
// folded in; a revolute or continuous joint gets ω = R·axis and v = −ω × p, with R and p the
// orientation and position of its joint frame in the base link's frame; a prismatic joint gets
// v = R·axis; the home pose M is the tip link's frame. Joint names, revolute and prismatic limits
// are kept ("continuous" joints have none), lengths are in metres (length_unit "m"), the robot is
// named as in <robot name="…">. The robot keeps the whole tree (Robot::tree()): links off the path
// move with the chain link they hang from, joints off it are held at their rest values (0 clamped
// into the limits), floating and planar ones at identity, mimic ones at their own rest value.
//
// An empty `base_link` means the root link; an empty `tip_link` means the one leaf link below the
// base (an error, listing the leaves, when there are several). Errors (ModelError) name the source
// and the link or joint: a missing link, a tip that is not below the base, a floating, planar or
// mimic joint on the path, malformed XML, or a model urdfdom rejects (its message is included).
#pragma once

#include <string>
#include <string_view>

#include "screwik/robot.hpp"

namespace screwik {

// Parses URDF text; `source` names it in error messages.
Robot robot_from_urdf_text(std::string_view xml, const std::string& base_link,
                           const std::string& tip_link, const std::string& source = "URDF");

Robot load_urdf(const std::string& path, const std::string& base_link = "",
                const std::string& tip_link = "");

// The whole tree of a URDF file, without choosing a chain (for listing its links).
KinematicTree load_urdf_tree(const std::string& path);

// False when screwik was built without urdfdom (SCREWIK_WITH_URDF=OFF or urdfdom not found); the
// functions above then throw ModelError saying so.
bool urdf_support_built();

}  // namespace screwik
