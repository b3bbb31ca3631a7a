#include "letter_f_path.hpp"

#include <cmath>
#include <cstdio>

#include "screwik/error.hpp"

namespace screwik::cli {

std::vector<Eigen::Vector3d> letter_f_corners_mm() {
  constexpr double kPlaneX = 400.0, kLeft = -60.0, kRight = 60.0, kMiddleEnd = 30.0;
  constexpr double kBottom = 100.0, kMiddle = 200.0, kTop = 300.0;
  return {{kPlaneX, kLeft, kBottom},
          {kPlaneX, kLeft, kTop},
          {kPlaneX, kRight, kTop},
          {kPlaneX, kLeft, kMiddle},
          {kPlaneX, kMiddleEnd, kMiddle}};
}

double quintic_timing(double tau) { return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau)); }

std::vector<TimedPose> letter_f_path(double rate_hz, double duration_s,
                                     double millimetres_to_model) {
  if (!(rate_hz > 0.0) || !(duration_s > 0.0)) {
    throw InputError("--rate-hz and --duration-s must be positive");
  }
  const std::vector<Eigen::Vector3d> corners = letter_f_corners_mm();
  const int segments = static_cast<int>(corners.size()) - 1;
  std::vector<double> segment_end_time(segments);
  double total_length = 0.0;
  for (int k = 0; k < segments; ++k) total_length += (corners[k + 1] - corners[k]).norm();
  double length_so_far = 0.0;
  for (int k = 0; k < segments; ++k) {
    length_so_far += (corners[k + 1] - corners[k]).norm();
    segment_end_time[k] = duration_s * length_so_far / total_length;
  }

  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() = Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal();
  const double count = std::round(duration_s * rate_hz) + 1.0;
  if (!(count <= kMaxLetterFPoses)) {
    char message[160];
    std::snprintf(message, sizeof message,
                  "--rate-hz %g x --duration-s %g makes %.3g poses, more than the %d allowed",
                  rate_hz, duration_s, count, kMaxLetterFPoses);
    throw InputError(message);
  }
  const int samples = static_cast<int>(count);
  std::vector<TimedPose> path;
  path.reserve(samples);
  int segment = 0;
  for (int i = 0; i < samples; ++i) {
    const double t = std::min(i / rate_hz, duration_s);
    while (segment < segments - 1 && t > segment_end_time[segment]) ++segment;
    const double start = segment == 0 ? 0.0 : segment_end_time[segment - 1];
    const double tau = std::clamp((t - start) / (segment_end_time[segment] - start), 0.0, 1.0);
    const Eigen::Vector3d point =
        corners[segment] + quintic_timing(tau) * (corners[segment + 1] - corners[segment]);
    pose.topRightCorner<3, 1>() = millimetres_to_model * point;
    path.push_back({t, pose});
  }
  return path;
}

}  // namespace screwik::cli
