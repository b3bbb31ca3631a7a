// A screwik Robot (product of exponentials, eq. 1) as a KDL::Chain.
//
// Segment i carries joint i as a KDL::Joint(origin, axis, RotAxis | TransAxis) with the screw
// axis of joint i in the base frame at Θ = 0: a revolute joint's axis ω through the point
// ω × v (the foot of the axis, since v = −ω × q), a prismatic joint's direction v through the
// origin. Every segment's tip frame at Θ = 0 is the identity except the last one's, which is the
// home pose M. KDL poses a segment as joint.pose(θ)·joint.pose(0)⁻¹·tip, which for these joints
// is e^{[S_i]θ}·tip, so the chain's forward kinematics is e^{[S_1]θ_1}…e^{[S_n]θ_n} M: each
// joint's frame is the product of the previous segments' frames, exactly as in eq. 1.
//
// Lengths are multiplied by `scale` (the KDL backends convert to metres, see
// metres_per_model_unit), and prismatic joint values with them.
#pragma once

#include <Eigen/Core>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include "screwik/robot.hpp"

namespace screwik::kdl_backend {

// Metres per model length unit, for a model whose unit screwik knows (metres_per_unit,
// length_unit.hpp). A model without a known unit is scaled by 1/L (Robot::length_scale) to the
// size of a metre-sized arm, the size KDL's LMA weights and tolerances are made for.
double metres_per_model_unit(const Robot& robot);

KDL::Chain to_kdl_chain(const Robot& robot, double scale);

KDL::Frame to_kdl_frame(const Eigen::Matrix4d& pose, double scale);
Eigen::Matrix4d from_kdl_frame(const KDL::Frame& frame, double scale);

// Joint values: angles unchanged, prismatic displacements multiplied (divided) by `scale`.
void to_kdl_joints(const Robot& robot, const Eigen::VectorXd& q, double scale, KDL::JntArray& out);
void from_kdl_joints(const Robot& robot, const KDL::JntArray& q, double scale,
                     Eigen::VectorXd& out);

}  // namespace screwik::kdl_backend
