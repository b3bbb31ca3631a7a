// The objective seen from one joint with every other joint fixed (paper eqs. 28–37), on which
// the coordinate-descent updates of ccd, iccd and niccd stand:
//     f(θ_i) = ‖R_i(θ_i) R_a − R_t‖² + λ‖R_i(θ_i) P_a + P_i(θ_i) − P_t‖²   (eq. 28).
// Every goal keeps this form (objective.hpp: f = ‖R A − B‖² + w‖P − P_e‖²), with R_a A and
// prefix⁻¹ B in place of R_a and R_t (for an axis goal, matrices whose first column alone is not
// zero) and w in place of λ; so the coefficients of eqs. 34–37 hold for each, unchanged.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "screwik/objective.hpp"
#include "screwik/workspace.hpp"

namespace screwik::native {

// A joint's view of the rest of the chain (eqs. 29–32).
struct JointFrame {
  Eigen::Matrix3d R_a, R_t;
  Eigen::Vector3d P_a, P_t;
};

// ∂f/∂θ_i = r1 cos θ_i − r2 sin θ_i + r3 θ_i + r4 (eq. 33), with r1…r4 of eqs. 34–37.
// Revolute joints have r3 = r4 = 0; prismatic joints r1 = r2 = 0 and r3 = 2λ|v|² (eq. 36 with λ
// restored on θ: the printed r3 lacks it; see docs/errata.md), which is 0 under an orientation
// goal: the joint does not move the tool's rotation.
struct JointCoefficients {
  double r1 = 0.0, r2 = 0.0, r3 = 0.0, r4 = 0.0;
};

// suffix[i] = e^{[S_i+1]θ_i+1}…e^{[S_n]θ_n} M, the transform whose rotation and position are R_ai
// and P_ai of eqs. 29–30, from the joint transforms of ws (after forward_kinematics).
void compute_suffixes(const Robot& robot, const Workspace& ws,
                      std::vector<Eigen::Matrix4d>& suffix);

// The frame of joint i given prefix = e^{[S_1]θ_1}…e^{[S_i−1]θ_i−1} and its suffix.
JointFrame joint_frame(const Objective& objective, const Eigen::Matrix4d& prefix,
                       const Eigen::Matrix4d& suffix);
JointCoefficients joint_coefficients(const Objective& objective, int joint,
                                     const JointFrame& frame);
// f(θ_i) of eq. 28, the other joints fixed by the frame.
double joint_value(const Objective& objective, int joint, const JointFrame& frame, double theta);

}  // namespace screwik::native
