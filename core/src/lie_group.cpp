#include "screwik/lie_group.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace screwik {

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

namespace {
// 1 − cos θ without cancellation: sin²θ / (1 + cos θ) while cos θ > 0. The plain difference loses
// every digit for small θ, which exp_se3 of a twist with a small rotation and a large translation
// (v/θ huge) would multiply back up.
double one_minus_cos(double sin_theta, double cos_theta) {
  return cos_theta > 0.0 ? sin_theta * sin_theta / (1.0 + cos_theta) : 1.0 - cos_theta;
}
}  // namespace

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w, double theta) {
  const Eigen::Matrix3d W = hat(w);
  const double s = std::sin(theta);
  return Eigen::Matrix3d::Identity() + s * W + one_minus_cos(s, std::cos(theta)) * W * W;
}

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& rotation_vector) {
  const double theta = rotation_vector.norm();
  if (theta < 1e-8) {
    // Second-order Taylor expansion: exact to rounding for θ below 1e-8.
    const Eigen::Matrix3d W = hat(rotation_vector);
    return Eigen::Matrix3d::Identity() + W + 0.5 * W * W;
  }
  return exp_so3(rotation_vector / theta, theta);
}

Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  const double cos_theta = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const Eigen::Vector3d s = vee(R);  // = sin θ · ω
  const double sin_theta = s.norm();
  const double theta = std::atan2(sin_theta, cos_theta);
  if (theta < 1e-8) return s;  // sin θ ≈ θ: first order, exact to rounding here.
  if (cos_theta > -0.9) return (theta / sin_theta) * s;
  // Near π, sin θ loses the axis: read it from the symmetric part, R + Rᵀ = 2I + 2(1 − cos θ)ωωᵀ,
  // using the largest diagonal entry of ωωᵀ, and take the sign from s.
  const Eigen::Matrix3d B = (R + R.transpose() - 2.0 * cos_theta * Eigen::Matrix3d::Identity()) /
                            (2.0 * (1.0 - cos_theta));
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Eigen::Vector3d w = B.col(k) / std::sqrt(std::max(B(k, k), 0.0));
  if (w.dot(s) < 0.0) w = -w;
  return theta * w.normalized();
}

// J_r⁻¹(φ) = I + [φ]/2 + (1/θ² − (1 + cos θ)/(2θ sin θ))[φ]², θ = |φ| (Barfoot, State Estimation
// for Robotics, eq. 7.77a with φ → −φ); the coefficient tends to 1/12 + θ²/720 as θ → 0.
Eigen::Matrix3d so3_right_jacobian_inverse(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d W = hat(phi);
  const double c = theta < 1e-4 ? 1.0 / 12.0 + theta * theta / 720.0
                                : 1.0 / (theta * theta) -
                                      (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Eigen::Matrix3d::Identity() + 0.5 * W + c * W * W;
}

// Rodrigues' formula and G(θ)v (paper eqs. 8–9) written out entry by entry for a unit ω: with
// t = 1 − cos θ, R = cos θ·I + t·ωωᵀ + sin θ·[ω] and, since [ω]²v = ω(ω·v) − v,
// G(θ)v = sin θ·v + t·ω×v + (θ − sin θ)(ω·v)ω. The hot path of forward kinematics: no 3×3 matrix
// products.
Eigen::Matrix4d exp_se3(const Vector6d& screw, double theta) {
  const Eigen::Vector3d w = screw.head<3>();
  const Eigen::Vector3d v = screw.tail<3>();
  Eigen::Matrix4d T;
  T.row(3) << 0.0, 0.0, 0.0, 1.0;
  if (w.squaredNorm() == 0.0) {
    T.topLeftCorner<3, 3>().setIdentity();
    T.topRightCorner<3, 1>() = v * theta;
    return T;
  }
  const double s = std::sin(theta), c = std::cos(theta), t = one_minus_cos(s, c);
  const double xy = t * w.x() * w.y(), xz = t * w.x() * w.z(), yz = t * w.y() * w.z();
  T(0, 0) = c + t * w.x() * w.x();
  T(1, 1) = c + t * w.y() * w.y();
  T(2, 2) = c + t * w.z() * w.z();
  T(0, 1) = xy - s * w.z();
  T(1, 0) = xy + s * w.z();
  T(0, 2) = xz + s * w.y();
  T(2, 0) = xz - s * w.y();
  T(1, 2) = yz - s * w.x();
  T(2, 1) = yz + s * w.x();
  T.topRightCorner<3, 1>() = s * v + t * w.cross(v) + ((theta - s) * w.dot(v)) * w;
  return T;
}

Eigen::Matrix4d exp_se3(const Vector6d& twist) {
  const double theta = twist.head<3>().norm();
  if (theta < 1e-8) {
    // First order in ω: R = I + [ω], p = v + ω×v/2; the dropped terms are below rounding.
    const Eigen::Vector3d w = twist.head<3>();
    const Eigen::Vector3d v = twist.tail<3>();
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<3, 3>(0, 0) = exp_so3(w);
    T.block<3, 1>(0, 3) = v + 0.5 * w.cross(v);
    return T;
  }
  return exp_se3(twist / theta, theta);
}

Vector6d log_se3(const Eigen::Matrix4d& T) {
  const Eigen::Matrix3d R = T.block<3, 3>(0, 0);
  const Eigen::Vector3d p = T.block<3, 1>(0, 3);
  const Eigen::Vector3d rv = log_so3(R);
  const double theta = rv.norm();
  Vector6d out;
  out.head<3>() = rv;
  if (theta < 1e-8) {
    // G⁻¹(θ) = I − [ω]θ/2 + O(θ²).
    out.tail<3>() = p - 0.5 * rv.cross(p);
    return out;
  }
  const Eigen::Matrix3d W = hat(rv / theta);
  const double half = 0.5 * theta;
  // Modern Robotics eq. 3.92: G⁻¹(θ) = I/θ − [ω]/2 + (1/θ − cot(θ/2)/2)[ω]²; v = G⁻¹(θ)p · θ.
  const Eigen::Matrix3d G_inv =
      Eigen::Matrix3d::Identity() / theta - 0.5 * W + (1.0 / theta - 0.5 / std::tan(half)) * W * W;
  out.tail<3>() = G_inv * p * theta;
  return out;
}

Eigen::Matrix4d inverse_se3(const Eigen::Matrix4d& T) {
  Eigen::Matrix4d inv = Eigen::Matrix4d::Identity();
  inv.block<3, 3>(0, 0) = T.block<3, 3>(0, 0).transpose();
  inv.block<3, 1>(0, 3) = -T.block<3, 3>(0, 0).transpose() * T.block<3, 1>(0, 3);
  return inv;
}

Matrix6d adjoint(const Eigen::Matrix4d& T) {
  const Eigen::Matrix3d R = T.block<3, 3>(0, 0);
  Matrix6d ad = Matrix6d::Zero();
  ad.block<3, 3>(0, 0) = R;
  ad.block<3, 3>(3, 3) = R;
  ad.block<3, 3>(3, 0) = hat(T.block<3, 1>(0, 3)) * R;
  return ad;
}

double orthonormality_error(const Eigen::Matrix3d& m) {
  return (m.transpose() * m - Eigen::Matrix3d::Identity()).norm();
}

Eigen::Matrix3d project_to_so3(const Eigen::Matrix3d& m) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

}  // namespace screwik
