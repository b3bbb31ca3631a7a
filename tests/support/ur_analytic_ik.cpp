#include "support/ur_analytic_ik.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "screwik/joint_configuration.hpp"

namespace screwik::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kAlpha[6] = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};

Eigen::Matrix4d dh(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d A;
  A << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return A;
}

void offsets(const UrGeometry& g, double d[6], double a[6]) {
  const double ds[6] = {g.d1, 0.0, 0.0, g.d4, g.d5, g.d6};
  const double as[6] = {0.0, g.a2, g.a3, 0.0, 0.0, 0.0};
  for (int i = 0; i < 6; ++i) {
    d[i] = ds[i];
    a[i] = as[i];
  }
}

}  // namespace

UrGeometry ur5_geometry() { return {0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823}; }

Eigen::Matrix4d ur_forward(const UrGeometry& geometry, const Eigen::VectorXd& theta) {
  double d[6], a[6];
  offsets(geometry, d, a);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) T = T * dh(theta[i], d[i], a[i], kAlpha[i]);
  return T;
}

Robot ur_robot(const UrGeometry& geometry) {
  double d[6], a[6];
  offsets(geometry, d, a);
  std::vector<Joint> joints;
  Eigen::Matrix4d frame = Eigen::Matrix4d::Identity();  // DH frame i−1 at θ = 0
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d axis = frame.block<3, 1>(0, 2);
    const Eigen::Vector3d origin = frame.block<3, 1>(0, 3);
    joints.push_back(Joint::revolute_through("joint" + std::to_string(i + 1), axis, origin)
                         .with_limits(-2 * kPi, 2 * kPi));
    frame = frame * dh(0.0, d[i], a[i], kAlpha[i]);
  }
  return Robot("ur5-dh", std::move(joints), frame, "m");
}

std::vector<Eigen::VectorXd> ur_inverse(const UrGeometry& g, const Eigen::Matrix4d& target) {
  std::vector<Eigen::VectorXd> solutions;
  const Eigen::Matrix3d R06 = target.topLeftCorner<3, 3>();
  const Eigen::Vector3d p06 = target.topRightCorner<3, 1>();
  // θ1: the wrist centre (origin 5) lies d4 along z1 = (s1, −c1, 0) from the base axis.
  const Eigen::Vector3d p05 = p06 - g.d6 * R06.col(2);
  const double radius = std::hypot(p05.x(), p05.y());
  if (radius < std::abs(g.d4)) return solutions;
  const double psi = std::atan2(p05.y(), p05.x());
  const double phi = std::asin(g.d4 / radius);
  for (const double theta1 : {psi + phi, psi + kPi - phi}) {
    const Eigen::Matrix4d T01 = dh(theta1, g.d1, 0.0, kAlpha[0]);
    const Eigen::Matrix3d R16 = T01.topLeftCorner<3, 3>().transpose() * R06;
    const Eigen::Vector3d p15 =
        T01.topLeftCorner<3, 3>().transpose() * (p05 - T01.topRightCorner<3, 1>());
    // R16 = Rz(θ2 + θ3 + θ4) Ry(−θ5) Rz(θ6): a ZYZ decomposition.
    const double c5 = std::clamp(R16(2, 2), -1.0, 1.0);
    for (const double theta5 : {std::acos(c5), -std::acos(c5)}) {
      const double s5 = std::sin(theta5);
      if (std::abs(s5) < 1e-9) continue;
      const double theta6 = std::atan2(-R16(2, 1) / s5, R16(2, 0) / s5);
      const double theta234 = std::atan2(-R16(1, 2) / s5, -R16(0, 2) / s5);
      // Origin 4 = origin 5 − d5 z4, z4 = (s234, −c234, 0) in frame 1; then a planar 2R arm.
      const double px = p15.x() - g.d5 * std::sin(theta234);
      const double py = p15.y() + g.d5 * std::cos(theta234);
      const double c3 = (px * px + py * py - g.a2 * g.a2 - g.a3 * g.a3) / (2 * g.a2 * g.a3);
      if (std::abs(c3) > 1.0) continue;
      for (const double theta3 : {std::acos(c3), -std::acos(c3)}) {
        const double theta2 = std::atan2(py, px) -
                              std::atan2(g.a3 * std::sin(theta3), g.a2 + g.a3 * std::cos(theta3));
        Eigen::VectorXd theta(6);
        theta << theta1, theta2, theta3, theta234 - theta2 - theta3, theta5, theta6;
        for (int i = 0; i < 6; ++i) theta[i] = wrap_angle(theta[i]);
        solutions.push_back(theta);
      }
    }
  }
  return solutions;
}

}  // namespace screwik::test
