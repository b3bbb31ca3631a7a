#include "screwik/robot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "screwik/error.hpp"
#include "screwik/objective.hpp"

namespace screwik {
namespace {

constexpr double kUnitTolerance = 1e-9;
// Lengths are squared (PErr, λ of eq. 75) and summed over the chain: below 1e150 they cannot
// overflow a double there.
constexpr double kLengthHeadroom = 1e8;

bool all_finite(const Eigen::Vector3d& x) { return x.allFinite(); }

std::string joint_label(const Joint& joint, std::size_t index) {
  std::ostringstream out;
  out << "joint " << index + 1;
  if (!joint.name.empty()) out << " ('" << joint.name << "')";
  return out.str();
}

std::string format_vector(const Eigen::Vector3d& x) {
  std::ostringstream out;
  out.precision(12);
  out << "[" << x.x() << ", " << x.y() << ", " << x.z() << "]";
  return out.str();
}

// FNV-1a over the bytes of the values that define the chain (−0 read as 0).
class Fingerprint {
 public:
  void add(double x) {
    if (x == 0.0) x = 0.0;
    add_bytes(&x, sizeof x);
  }
  void add(int x) { add_bytes(&x, sizeof x); }
  std::uint64_t value() const { return hash_; }

 private:
  void add_bytes(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) hash_ = (hash_ ^ bytes[k]) * 0x100000001B3ull;
  }
  std::uint64_t hash_ = 0xCBF29CE484222325ull;
};

}  // namespace

const char* to_string(JointType type) {
  return type == JointType::kRevolute ? "revolute" : "prismatic";
}

Vector6d Joint::screw() const {
  Vector6d s;
  s << omega, v;
  return s;
}

Joint Joint::revolute(std::string name, const Eigen::Vector3d& omega, const Eigen::Vector3d& v) {
  Joint j;
  j.name = std::move(name);
  j.type = JointType::kRevolute;
  j.omega = omega;
  j.v = v;
  return j;
}

Joint Joint::revolute_through(std::string name, const Eigen::Vector3d& omega,
                              const Eigen::Vector3d& point_on_axis) {
  return revolute(std::move(name), omega, -omega.cross(point_on_axis));  // eq. 4
}

Joint Joint::prismatic(std::string name, const Eigen::Vector3d& direction) {
  Joint j;
  j.name = std::move(name);
  j.type = JointType::kPrismatic;
  j.v = direction;
  return j;
}

Joint& Joint::with_limits(double lower_limit, double upper_limit) {
  has_limits = true;
  lower = lower_limit;
  upper = upper_limit;
  return *this;
}

Robot::Robot(std::string name, std::vector<Joint> joints, const Eigen::Matrix4d& home,
             std::string length_unit)
    : name_(std::move(name)),
      joints_(std::move(joints)),
      home_(home),
      length_unit_(std::move(length_unit)) {
  const std::string model = "robot '" + name_ + "': ";
  if (!home_.allFinite()) throw ModelError(model + "home pose M contains NaN or infinity");
  if (!std::isfinite(home_.topRightCorner<3, 1>().squaredNorm() * kLengthHeadroom)) {
    throw ModelError(model +
                     "home pose M: the position is too far out (|p| must stay below 1e150)");
  }
  const Eigen::Matrix3d Rm = home_.block<3, 3>(0, 0);
  const double ortho = orthonormality_error(Rm);
  if (ortho > 1e-9 || Rm.determinant() <= 0.0) {
    std::ostringstream out;
    out << model << "home pose M is not in SE(3): ||R^T R - I|| = " << ortho
        << ", det R = " << Rm.determinant() << " (allowed: ||R^T R - I|| <= 1e-9, det R > 0)";
    throw ModelError(out.str());
  }
  if (home_.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw ModelError(model + "home pose M must have last row [0, 0, 0, 1]");
  }

  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    const std::string where = model + joint_label(j, i) + ": ";
    for (std::size_t k = 0; k < i && !j.name.empty(); ++k) {
      if (joints_[k].name == j.name) {
        throw ModelError(where + "joint " + std::to_string(k + 1) +
                         " has the same name: joint names must be unique");
      }
    }
    if (!all_finite(j.omega)) throw ModelError(where + "omega contains NaN or infinity");
    if (!all_finite(j.v)) throw ModelError(where + "v contains NaN or infinity");
    if (!std::isfinite(j.v.squaredNorm() * kLengthHeadroom) ||
        (j.has_limits &&
         !std::isfinite((j.lower * j.lower + j.upper * j.upper) * kLengthHeadroom))) {
      throw ModelError(where + "v or limits too large (lengths must stay below 1e150)");
    }
    if (std::isnan(j.lower) || std::isnan(j.upper)) throw ModelError(where + "limits are NaN");
    if (j.has_limits && (std::isinf(j.lower) || std::isinf(j.upper))) {
      std::ostringstream out;
      out << where << "limits [" << j.lower << ", " << j.upper
          << "] must be finite (a joint without limits gives none)";
      throw ModelError(out.str());
    }
    if (j.has_limits && j.lower > j.upper) {
      std::ostringstream out;
      out << where << "limits: lower " << j.lower << " > upper " << j.upper;
      throw ModelError(out.str());
    }
    if (j.is_revolute()) {
      if (std::abs(j.omega.norm() - 1.0) > kUnitTolerance) {
        throw ModelError(where + "omega " + format_vector(j.omega) +
                         " is not a unit vector (|omega| must be 1 within 1e-9)");
      }
    } else {
      if (j.omega.norm() != 0.0) {
        throw ModelError(where + "a prismatic joint has omega = 0, got " + format_vector(j.omega));
      }
      if (std::abs(j.v.norm() - 1.0) > kUnitTolerance) {
        throw ModelError(where + "v " + format_vector(j.v) +
                         " of a prismatic joint is not a unit vector (|v| must be 1 within 1e-9)");
      }
    }
  }

  // Length scale L (see the header).
  double max_axis_distance = 0.0;
  for (const Joint& j : joints_) {
    if (j.is_revolute()) max_axis_distance = std::max(max_axis_distance, j.v.norm());
  }
  const double revolute_part = home_.block<3, 1>(0, 3).norm() + max_axis_distance;
  double prismatic_part = 0.0;
  for (const Joint& j : joints_) {
    if (!j.is_prismatic()) continue;
    prismatic_part += j.has_limits ? std::max(std::abs(j.lower), std::abs(j.upper)) : revolute_part;
  }
  length_scale_ = revolute_part + prismatic_part;
  if (!(length_scale_ > 0.0)) length_scale_ = 1.0;

  // Only now is the pitch test meaningful: ω·v = 0 beyond 1e-9·L means a helical joint.
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    if (j.is_revolute() && std::abs(j.omega.dot(j.v)) > 1e-9 * length_scale_) {
      std::ostringstream out;
      out << model << joint_label(j, i) << ": omega . v = " << j.omega.dot(j.v)
          << " is not 0: helical (pitched) joints are not supported; give v = -omega x q";
      throw ModelError(out.str());
    }
  }

  default_lambda_ = estimate_lambda(*this);

  Fingerprint fingerprint;
  fingerprint.add(dof());
  for (const Joint& j : joints_) {
    fingerprint.add(static_cast<int>(j.type));
    fingerprint.add(j.has_limits ? 1 : 0);
    for (int k = 0; k < 3; ++k) fingerprint.add(j.omega[k]);
    for (int k = 0; k < 3; ++k) fingerprint.add(j.v[k]);
    if (j.has_limits) {
      fingerprint.add(j.lower);
      fingerprint.add(j.upper);
    }
  }
  for (int k = 0; k < 16; ++k) fingerprint.add(home_(k));
  fingerprint_ = fingerprint.value();
}

Eigen::VectorXd Robot::nominal_configuration() const {
  Eigen::VectorXd q(dof());
  for (int i = 0; i < dof(); ++i) {
    const Joint& j = joint(i);
    q[i] = j.has_limits ? 0.5 * (j.lower + j.upper) : 0.0;
  }
  return q;
}

bool Robot::within_limits(const Eigen::VectorXd& q, double slack) const {
  if (q.size() != dof() || !q.allFinite()) return false;
  for (int i = 0; i < dof(); ++i) {
    const Joint& j = joint(i);
    if (j.has_limits && (q[i] < j.lower - slack || q[i] > j.upper + slack)) return false;
  }
  return true;
}

void Robot::check_configuration(const Eigen::VectorXd& q, const char* what) const {
  if (q.size() != dof()) {
    std::ostringstream out;
    out << what << " has " << q.size() << " values, but robot '" << name_ << "' has " << dof()
        << " joints";
    throw InputError(out.str());
  }
  for (int i = 0; i < dof(); ++i) {
    if (!std::isfinite(q[i])) {
      std::ostringstream out;
      out << what << ": value " << i + 1 << " (joint '" << joint(i).name << "') is " << q[i];
      throw InputError(out.str());
    }
  }
}

Robot Robot::scaled(double k, std::string length_unit) const {
  std::vector<Joint> joints = joints_;
  for (Joint& j : joints) {
    if (j.is_revolute()) {
      j.v *= k;
    } else if (j.has_limits) {
      j.lower *= k;
      j.upper *= k;
    }
  }
  Eigen::Matrix4d home = home_;
  home.block<3, 1>(0, 3) *= k;
  return Robot(name_, std::move(joints), home, std::move(length_unit));
}

}  // namespace screwik
