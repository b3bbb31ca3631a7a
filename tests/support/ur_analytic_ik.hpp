// Independent truth for UR arms: the closed-form inverse kinematics of K. Hawkins, "Analytic
// Inverse Kinematics for the Universal Robots UR-5/UR-10 Arms" (2013), on Universal Robots'
// published Denavit–Hartenberg parameters, and that arm as a screwik Robot.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "screwik/robot.hpp"

namespace screwik::test {

// Standard DH: A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i), α = (π/2, 0, 0, π/2, −π/2, 0).
struct UrGeometry {
  double d1, a2, a3, d4, d5, d6;
};
// UR5 (CB3), metres: d1 = 0.089159, a2 = −0.425, a3 = −0.39225, d4 = 0.10915, d5 = 0.09465,
// d6 = 0.0823 — the geometry of models/urdf/ur5.urdf from "base" to "tool0".
UrGeometry ur5_geometry();

// The DH forward kinematics T_06(θ).
Eigen::Matrix4d ur_forward(const UrGeometry& geometry, const Eigen::VectorXd& theta);

// The arm as a PoE model: joint i turns about DH axis z_{i−1} through origin o_{i−1} at θ = 0,
// M = T_06(0); every joint limited to ±2π (the UR5's working range), lengths in metres.
Robot ur_robot(const UrGeometry& geometry);

// Every solution of T_06(θ) = target (up to 8), each joint in (−π, π]; solutions at a wrist
// singularity (sin θ5 ≈ 0) are left out.
std::vector<Eigen::VectorXd> ur_inverse(const UrGeometry& geometry, const Eigen::Matrix4d& target);

}  // namespace screwik::test
