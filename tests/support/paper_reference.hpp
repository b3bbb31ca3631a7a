// The paper's printed data, read from tests/data/paper_robots.json: a copy of the paper's tables
// (Tables 1–4) and of the goal poses of eqs. 76 and 78.
#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "screwik/robot.hpp"

namespace screwik::test {

struct PaperRobot {
  std::string paper_name;    // as in the paper: "3R", "SCARA", "UR5", "StanfordArm", …
  std::string builtin_name;  // screwik's built-in name: "3r", "scara", "ur5", "stanford", …
  bool has_goal = false;     // SCARA, UR5, Stanford Arm and WAM7R have Θ_goal and T_goal
  Eigen::VectorXd theta_goal;
  std::map<std::string, Eigen::VectorXd> theta_in;  // "in1", "in2" (Table 3) or "in" (Table 4)
  Eigen::Matrix4d T_goal_printed = Eigen::Matrix4d::Identity();   // 4 decimals, as printed
  Eigen::Matrix4d T_goal_computed = Eigen::Matrix4d::Identity();  // FK(Θ_goal) in float64
  // The joints and M as printed (Tables 1–2), to check the built-in model against.
  std::vector<std::string> joint_types;
  std::vector<Eigen::Vector3d> omega, v;
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
};

const std::vector<PaperRobot>& paper_robots();
// By built-in name ("ur5") or paper name ("UR5"); throws std::out_of_range when absent.
const PaperRobot& paper_robot(const std::string& name);

}  // namespace screwik::test
