// A serial robot in the product-of-exponentials form (paper eqs. 1–9): a list of joints, each a
// screw axis expressed in the base frame at the home pose, and the home pose M of the tool.
//
// A Robot is immutable once built and safe to share between threads (Pinocchio's Model); every
// temporary a computation needs lives in a Workspace (workspace.hpp).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "screwik/lie_group.hpp"

namespace screwik {

enum class JointType { kRevolute, kPrismatic };

const char* to_string(JointType type);

struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  // Revolute: unit ω and v = −ω × q (zero pitch, ω·v = 0). Prismatic: ω = 0 and unit v.
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  bool has_limits = false;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();

  Vector6d screw() const;
  bool is_revolute() const { return type == JointType::kRevolute; }
  bool is_prismatic() const { return type == JointType::kPrismatic; }
  // A revolute joint without limits turns freely; its angle is reported wrapped to (−π, π].
  bool is_continuous() const { return is_revolute() && !has_limits; }

  static Joint revolute(std::string name, const Eigen::Vector3d& omega, const Eigen::Vector3d& v);
  static Joint revolute_through(std::string name, const Eigen::Vector3d& omega,
                                const Eigen::Vector3d& point_on_axis);
  static Joint prismatic(std::string name, const Eigen::Vector3d& direction);
  Joint& with_limits(double lower_limit, double upper_limit);
};

class Robot {
 public:
  // Validates the chain; throws ModelError naming the joint and field that is wrong (a joint's
  // name, when given, must differ from every other joint's: names select joints).
  Robot(std::string name, std::vector<Joint> joints, const Eigen::Matrix4d& home,
        std::string length_unit = "");

  const std::string& name() const { return name_; }
  const std::string& length_unit() const { return length_unit_; }
  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<Joint>& joints() const { return joints_; }
  const Joint& joint(int i) const { return joints_[static_cast<std::size_t>(i)]; }
  const Eigen::Matrix4d& home() const { return home_; }

  // The length scale L: ‖p_M‖ + the largest distance of a revolute axis from the base origin
  // + Σ over prismatic joints of max(|lower|, |upper|) (a prismatic joint without limits counts
  // as the revolute part of L). Scaling the model's lengths by k scales L by k. L = 1 for a model
  // whose every length is zero.
  double length_scale() const { return length_scale_; }

  // λ of paper eq. 75 for this robot, estimate_lambda(*this) (objective.hpp), computed once.
  double default_lambda() const { return default_lambda_; }

  // A hash of what the robot is — joint types, screws, limits and M, not its name — so that a
  // workspace can tell the robot it was made for from another with the same joint count.
  std::uint64_t fingerprint() const { return fingerprint_; }

  // The middle of the limits, 0 for a joint without limits: the nominal seed (TRAC-IK's choice).
  Eigen::VectorXd nominal_configuration() const;
  // True when q has dof() finite entries within the limits (to `slack`).
  bool within_limits(const Eigen::VectorXd& q, double slack = 0.0) const;
  // Throws InputError unless q has dof() finite values.
  void check_configuration(const Eigen::VectorXd& q, const char* what = "joint vector") const;

  // A copy with every length multiplied by k (screw v, home position, prismatic limits).
  Robot scaled(double k, std::string length_unit) const;

 private:
  std::string name_;
  std::vector<Joint> joints_;
  Eigen::Matrix4d home_;
  std::string length_unit_;
  double length_scale_ = 1.0;
  double default_lambda_ = 1.0;
  std::uint64_t fingerprint_ = 0;
};

}  // namespace screwik
