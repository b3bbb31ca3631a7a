#include "screwik/posture.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "screwik/product_of_exponentials.hpp"
#include "screwik/selection.hpp"

namespace screwik {
namespace {

constexpr struct {
  PostureKind kind;
  const char* name;
} kNames[] = {{PostureKind::kNone, "none"},
              {PostureKind::kPreferred, "preferred"},
              {PostureKind::kManipulability, "manipulability"}};

// The central-difference step of the manipulability gradient (radians, or lengths / L).
constexpr double kDifferenceStep = 1e-6;

}  // namespace

const char* to_string(PostureKind kind) {
  for (const auto& entry : kNames) {
    if (entry.kind == kind) return entry.name;
  }
  return "unknown";
}

std::optional<PostureKind> parse_posture_kind(std::string_view name) {
  for (const auto& entry : kNames) {
    if (name == entry.name) return entry.kind;
  }
  return std::nullopt;
}

std::vector<std::string> posture_kind_names() {
  std::vector<std::string> names;
  for (const auto& entry : kNames) names.emplace_back(entry.name);
  return names;
}

std::string posture_problem(const Robot& robot, const PostureOptions& options) {
  const auto check = [&](const Eigen::VectorXd& v, const char* field, bool weights) -> std::string {
    if (v.size() == 0) return "";
    if (v.size() != robot.dof()) {
      return std::string("posture ") + field + ": " + std::to_string(v.size()) +
             " values for a robot of " + std::to_string(robot.dof()) + " joints";
    }
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i]) || (weights && v[i] < 0.0)) {
        return std::string("posture ") + field + " " + std::to_string(i + 1) + ": " +
               std::to_string(v[i]) + (weights ? " is not a finite value ≥ 0" : " is not finite");
      }
    }
    return "";
  };
  if (options.max_steps < 0) {
    return "posture max_steps: " + std::to_string(options.max_steps) + " is negative";
  }
  std::string problem = check(options.preferred, "preferred", false);
  if (problem.empty()) problem = check(options.weights, "weights", true);
  return problem;
}

PostureWorkspace::PostureWorkspace(const Robot& robot)
    : direction(robot.dof()),
      trial(robot.dof()),
      centre_(robot.dof()),
      weights_(robot.dof()),
      gradient_(robot.dof()),
      probe_(robot.dof()),
      jacobian_(6, robot.dof()),
      kinematics_(robot) {}

void PostureWorkspace::prepare(const Robot& robot, const PostureOptions& options) {
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    const bool limited = joint.has_limits && joint.upper > joint.lower;
    centre_[i] = options.preferred.size() != 0 ? options.preferred[i]
                 : joint.has_limits            ? 0.5 * (joint.lower + joint.upper)
                                               : 0.0;
    const double range = joint.upper - joint.lower;
    weights_[i] = options.weights.size() != 0 ? options.weights[i]
                  : limited                   ? 1.0 / (range * range)
                                              : 0.0;
  }
}

double PostureWorkspace::cost(const Robot& robot, PostureKind kind,
                              const Eigen::Ref<const Eigen::VectorXd>& q) {
  switch (kind) {
    case PostureKind::kPreferred:
      return (weights_.array() * (q - centre_).array().square()).sum() / robot.dof();
    case PostureKind::kManipulability:
      return -jacobian_measures(robot, q, kinematics_).manipulability;
    case PostureKind::kNone:
      break;
  }
  return 0.0;
}

bool PostureWorkspace::descend(const Robot& robot, PostureKind kind,
                               const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (kind == PostureKind::kNone) return false;
  if (kind == PostureKind::kPreferred) {
    gradient_ = (2.0 / robot.dof()) * weights_.cwiseProduct(q - centre_);
  } else {
    for (int i = 0; i < robot.dof(); ++i) {
      const double h =
          robot.joint(i).is_revolute() ? kDifferenceStep : kDifferenceStep * robot.length_scale();
      probe_ = q;
      probe_[i] += h;
      const double plus = cost(robot, kind, probe_);
      probe_[i] -= 2.0 * h;
      gradient_[i] = (plus - cost(robot, kind, probe_)) / (2.0 * h);
    }
  }
  forward_kinematics(robot, q, kinematics_);
  space_jacobian(kinematics_, jacobian_);
  jacobian_.bottomRows<3>() /= robot.length_scale();
  // N g = g − Jᵀ (J Jᵀ)⁻¹ J g, slightly damped so that a singular J stays solvable.
  Matrix6d gram;
  gram.noalias() = jacobian_.lazyProduct(jacobian_.transpose());
  gram.diagonal().array() += 1e-12 * (1.0 + gram.diagonal().maxCoeff());
  Vector6d projected;
  projected.noalias() = jacobian_ * gradient_;
  const Vector6d row_space = gram.ldlt().solve(projected);
  direction.noalias() = jacobian_.transpose() * row_space;
  direction -= gradient_;
  return direction.cwiseAbs().maxCoeff() > 1e-9 * (1.0 + gradient_.cwiseAbs().maxCoeff());
}

}  // namespace screwik
