// The output file of `screwik trajectory`: one line per point of a solved path (screwik/
// trajectory.hpp).
#pragma once

#include <ostream>

#include "screwik/robot.hpp"
#include "screwik/trajectory.hpp"

namespace screwik::cli {

// Header: t,x,y,z,qw,qx,qy,qz (target), x_fk,y_fk,z_fk (achieved), q1..qn, dq1..dqn, ddq1..ddqn,
// err_rot,err_pos,status,iterations,solve_us,jump (0 or 1),err_angle (rad),branch_change (0 or 1),
// phase (warm_start, near_restart, random_restart or not_solved: what found q).
void write_trajectory_csv(const Robot& robot, const Trajectory& trajectory, std::ostream& out);

}  // namespace screwik::cli
