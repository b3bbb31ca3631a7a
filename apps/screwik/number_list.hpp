// Lists of numbers given as one command-line value: "0.1 -0.2 1e-3" or "0.1, -0.2, 1e-3".
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "screwik/robot.hpp"

namespace screwik::cli {

// Whether parse_number_list takes infinities ("inf", "-inf", as strtod spells them).
enum class Infinities { kRejected, kAccepted };

// Throws InputError naming `option` and the entry that is not a finite number (nor an infinity,
// when they are accepted).
std::vector<double> parse_number_list(const std::string& text, const std::string& option,
                                      Infinities infinities = Infinities::kRejected);

// One value per joint (radians for revolute joints, model length units for prismatic ones).
// Throws InputError saying how many joints the robot has when the count is wrong.
Eigen::VectorXd parse_joint_values(const std::string& text, const Robot& robot,
                                   const std::string& option);

// Three numbers "x y z"; throws InputError naming `option` for another count.
Eigen::Vector3d parse_vector3(const std::string& text, const std::string& option);
// Three numbers of a unit vector (to kUnitVectorTolerance, screwik/goal.hpp); throws InputError
// naming `option` and the norm otherwise.
Eigen::Vector3d parse_unit_vector(const std::string& text, const std::string& option);

}  // namespace screwik::cli
