#include "trajectory_csv.hpp"

#include <Eigen/Geometry>

#include "screwik/pose_error.hpp"

namespace screwik::cli {

void write_trajectory_csv(const Robot& robot, const Trajectory& trajectory, std::ostream& out) {
  out << "t,x,y,z,qw,qx,qy,qz,x_fk,y_fk,z_fk";
  for (const char* prefix : {"q", "dq", "ddq"}) {
    for (int j = 1; j <= robot.dof(); ++j) out << ',' << prefix << j;
  }
  out << ",err_rot,err_pos,status,iterations,solve_us,jump,err_angle,branch_change,phase\n";
  out.precision(17);
  for (const TrajectoryPoint& point : trajectory.points) {
    const Eigen::Matrix4d& pose = point.target.pose;
    const Eigen::Quaterniond rotation(Eigen::Matrix3d(pose.topLeftCorner<3, 3>()));
    out << point.target.t << ',' << pose(0, 3) << ',' << pose(1, 3) << ',' << pose(2, 3) << ','
        << rotation.w() << ',' << rotation.x() << ',' << rotation.y() << ',' << rotation.z();
    for (int k = 0; k < 3; ++k) out << ',' << point.achieved_position[k];
    for (const Eigen::VectorXd* values : {&point.q, &point.velocity, &point.acceleration}) {
      for (int j = 0; j < robot.dof(); ++j) out << ',' << (*values)[j];
    }
    out << ',' << point.err_rot << ',' << point.err_pos << ',' << to_string(point.status) << ','
        << point.iterations << ',' << point.solve_us << ',' << (point.jump ? 1 : 0) << ','
        << rotation_angle(point.err_rot) << ',' << (point.branch_change ? 1 : 0) << ','
        << to_string(point.phase) << '\n';
  }
}

}  // namespace screwik::cli
