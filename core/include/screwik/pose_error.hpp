// The error measures of paper eq. 77, which every backend and app reports.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace screwik {

struct PoseError {
  double rotation = 0.0;  // Err_R = ‖R − R_e‖_F, about √2 × the rotation angle between them
  double position = 0.0;  // Err_P = ‖P − P_e‖, in the model's length unit
};

// The rotation angle θ ∈ [0, π] between R and R_e, from Err_R: ‖R − R_e‖_F² = 4(1 − cos θ) =
// 8 sin²(θ/2), exactly, so Err_R ≈ √2·θ for small angles.
inline double rotation_angle(double err_rot) {
  if (std::isnan(err_rot)) return err_rot;  // no solution (invalid input)
  return 2.0 * std::asin(std::min(1.0, err_rot / (2.0 * std::numbers::sqrt2)));
}

// The Err_R of a rotation by `angle` radians (angles of π and more: the largest Err_R, 2√2), the
// inverse of rotation_angle on [0, π].
inline double rotation_error_of_angle(double angle) {
  return 2.0 * std::numbers::sqrt2 * std::sin(std::min(angle, std::numbers::pi) / 2.0);
}

inline PoseError pose_error(const Eigen::Matrix4d& pose, const Eigen::Matrix4d& target) {
  return {(pose.topLeftCorner<3, 3>() - target.topLeftCorner<3, 3>()).norm(),
          (pose.topRightCorner<3, 1>() - target.topRightCorner<3, 1>()).norm()};
}

}  // namespace screwik
