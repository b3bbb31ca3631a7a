#include "kdl_chain.hpp"

#include <kdl/joint.hpp>
#include <kdl/segment.hpp>

#include "screwik/length_unit.hpp"

namespace screwik::kdl_backend {
namespace {

KDL::Vector to_kdl_vector(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

}  // namespace

double metres_per_model_unit(const Robot& robot) {
  return metres_per_unit(robot.length_unit()).value_or(1.0 / robot.length_scale());
}

KDL::Chain to_kdl_chain(const Robot& robot, double scale) {
  KDL::Chain chain;
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    const KDL::Joint kdl_joint =
        joint.is_revolute()
            ? KDL::Joint(joint.name, to_kdl_vector(scale * joint.omega.cross(joint.v)),
                         to_kdl_vector(joint.omega), KDL::Joint::RotAxis)
            : KDL::Joint(joint.name, KDL::Vector::Zero(), to_kdl_vector(joint.v),
                         KDL::Joint::TransAxis);
    const KDL::Frame tip =
        i + 1 == robot.dof() ? to_kdl_frame(robot.home(), scale) : KDL::Frame::Identity();
    chain.addSegment(KDL::Segment(joint.name, kdl_joint, tip));
  }
  return chain;
}

KDL::Frame to_kdl_frame(const Eigen::Matrix4d& pose, double scale) {
  const Eigen::Matrix4d& T = pose;
  return KDL::Frame(KDL::Rotation(T(0, 0), T(0, 1), T(0, 2), T(1, 0), T(1, 1), T(1, 2), T(2, 0),
                                  T(2, 1), T(2, 2)),
                    KDL::Vector(scale * T(0, 3), scale * T(1, 3), scale * T(2, 3)));
}

Eigen::Matrix4d from_kdl_frame(const KDL::Frame& frame, double scale) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T(r, c) = frame.M(r, c);
    T(r, 3) = frame.p(r) / scale;
  }
  return T;
}

void to_kdl_joints(const Robot& robot, const Eigen::VectorXd& q, double scale, KDL::JntArray& out) {
  for (int i = 0; i < robot.dof(); ++i) {
    out(i) = robot.joint(i).is_prismatic() ? scale * q[i] : q[i];
  }
}

void from_kdl_joints(const Robot& robot, const KDL::JntArray& q, double scale,
                     Eigen::VectorXd& out) {
  for (int i = 0; i < robot.dof(); ++i) {
    out[i] = robot.joint(i).is_prismatic() ? q(i) / scale : q(i);
  }
}

}  // namespace screwik::kdl_backend
