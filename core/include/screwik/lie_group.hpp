// SO(3) and SE(3) in the conventions of Modern Robotics (Lynch & Park), which the paper follows:
// a twist is (ω, v) with the angular part first, [S] = [[ω], v; 0, 0].
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace screwik {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// [ω]: the skew-symmetric matrix with [ω] x = ω × x (paper eq. 6).
Eigen::Matrix3d hat(const Eigen::Vector3d& omega);
// Inverse of hat; reads the skew-symmetric part of m.
Eigen::Vector3d vee(const Eigen::Matrix3d& m);

// Rodrigues' formula for exp([ω]θ) with |ω| = 1 (paper eq. 8).
Eigen::Matrix3d exp_so3(const Eigen::Vector3d& unit_omega, double theta);
// exp of an arbitrary rotation vector (axis·angle).
Eigen::Matrix3d exp_so3(const Eigen::Vector3d& rotation_vector);
// The rotation vector of R, angle in [0, π]; accurate near 0 and near π.
Eigen::Vector3d log_so3(const Eigen::Matrix3d& rotation);
// The inverse of SO(3)'s right Jacobian at the rotation vector φ (|φ| < π): for a small body-frame
// turn δ, log(exp(φ) exp(δ)) = φ + J_r⁻¹(φ) δ + O(δ²). The left Jacobian's inverse is its
// transpose, J_l⁻¹(φ) = J_r⁻¹(φ)ᵀ: log(exp(δ) exp(φ)) = φ + J_l⁻¹(φ) δ + O(δ²).
Eigen::Matrix3d so3_right_jacobian_inverse(const Eigen::Vector3d& rotation_vector);

// exp([S]θ) for a screw S = (ω, v) with |ω| = 1 or (ω = 0, |v| = 1) (paper eqs. 7–9).
Eigen::Matrix4d exp_se3(const Vector6d& screw, double theta);
// exp of an arbitrary twist (ω, v) (not necessarily normalised).
Eigen::Matrix4d exp_se3(const Vector6d& twist);
// The twist (ω, v) with exp_se3(log_se3(T)) = T.
Vector6d log_se3(const Eigen::Matrix4d& transform);

// The inverse of a rigid transform, using Rᵀ.
Eigen::Matrix4d inverse_se3(const Eigen::Matrix4d& transform);
// Ad_T: maps a twist expressed in frame b to frame s for T = T_sb.
Matrix6d adjoint(const Eigen::Matrix4d& transform);

// ‖RᵀR − I‖_F, the distance of a 3×3 matrix from orthonormality.
double orthonormality_error(const Eigen::Matrix3d& m);
// The rotation closest to m in the Frobenius norm (SVD projection onto SO(3)).
Eigen::Matrix3d project_to_so3(const Eigen::Matrix3d& m);

}  // namespace screwik
