#include "screwik/posture.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "screwik/option_check.hpp"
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

// Relative to σ_1, the singular values whose terms the manipulability gradient leaves out.
constexpr double kSingularValueFloor = 1e-8;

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

std::string PostureOptions::problem() const {
  const auto check = [](const Eigen::VectorXd& v, const char* field, bool weights) {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i]) || (weights && v[i] < 0.0)) {
        return std::string("option 'posture.") + field + "' value " + std::to_string(i + 1) + ": " +
               std::to_string(v[i]) + (weights ? " is not a finite value >= 0" : " is not finite");
      }
    }
    return std::string();
  };
  return OptionCheck()
      .require(max_steps >= 0, "posture.max_steps", "an integer >= 0", max_steps)
      .include(check(preferred, "preferred", false))
      .include(check(weights, "weights", true))
      .problem();
}

std::string posture_problem(const Robot& robot, const PostureOptions& options) {
  const auto check_size = [&](const Eigen::VectorXd& v, const char* field) {
    if (v.size() == 0 || v.size() == robot.dof()) return std::string();
    return std::string("option 'posture.") + field + "': " + std::to_string(v.size()) +
           " values for a robot of " + std::to_string(robot.dof()) + " joints";
  };
  return OptionCheck()
      .include(options.problem())
      .include(check_size(options.preferred, "preferred"))
      .include(check_size(options.weights, "weights"))
      .problem();
}

PostureWorkspace::PostureWorkspace(const Robot& robot)
    : direction(robot.dof()),
      trial(robot.dof()),
      centre_(robot.dof()),
      weights_(robot.dof()),
      gradient_(robot.dof()),
      jacobian_(6, robot.dof()),
      product_gradient_(6, robot.dof()),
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

const Eigen::VectorXd& PostureWorkspace::cost_gradient(const Robot& robot, PostureKind kind,
                                                       const Eigen::Ref<const Eigen::VectorXd>& q) {
  switch (kind) {
    case PostureKind::kPreferred:
      gradient_ = (2.0 / robot.dof()) * weights_.cwiseProduct(q - centre_);
      return gradient_;
    case PostureKind::kManipulability:
      manipulability_gradient(robot, q);
      gradient_ = -gradient_;
      return gradient_;
    case PostureKind::kNone:
      break;
  }
  gradient_.setZero();
  return gradient_;
}

// ∂m/∂θ_i of m = σ_1⋯σ_r of the scaled body Jacobian J̃ (jacobian_measures), into gradient_.
// With J̃ = U Σ Vᵀ and ∂σ_k = u_kᵀ ∂J̃ v_k, ∂m/∂θ_i = ⟨G, ∂J̃/∂θ_i⟩ for G = Σ_k c_k u_k v_kᵀ,
// c_k = ∏_{l≠k} σ_l. U and σ come from the fixed-size 6×6 J̃J̃ᵀ (JacobiSVD of a 6×n J̃ allocates
// for n > 6), and v_k = J̃ᵀu_k / σ_k, so G = W J̃ with W = Σ_k (c_k / σ_k) u_k u_kᵀ. A body column
// depends on the joints after it only: ∂J̃_j/∂θ_i = ad(J̃_j) J̃_i for i > j, else 0 (dividing the
// linear rows by L commutes with ad). So ∂m/∂θ_i = a_iᵀ J̃_i with a_i = Σ_{j<i} ad(J̃_j)ᵀ G_j,
// accumulated along the chain.
void PostureWorkspace::manipulability_gradient(const Robot& robot,
                                               const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Eigen::Matrix4d& pose = forward_kinematics(robot, q, kinematics_);
  const Eigen::Matrix3d Rt = pose.topLeftCorner<3, 3>().transpose();
  const Eigen::Vector3d p = pose.topRightCorner<3, 1>();
  const double inverse_length = 1.0 / robot.length_scale();
  const int n = robot.dof();
  for (int j = 0; j < n; ++j) {
    const Vector6d& screw = kinematics_.space_screws[static_cast<std::size_t>(j)];
    const Eigen::Vector3d w = screw.head<3>();
    jacobian_.col(j).head<3>() = Rt * w;
    jacobian_.col(j).tail<3>() = inverse_length * (Rt * (screw.tail<3>() + w.cross(p)));
  }
  Matrix6d gram;
  gram.noalias() = jacobian_ * jacobian_.transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(gram);
  const Vector6d sigma = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  const int first = 6 - std::min(6, n);  // the r = min(6, n) largest
  Matrix6d weight = Matrix6d::Zero();
  for (int k = first; k < 6; ++k) {
    // Below this J̃ᵀu_k is rounding noise: the arm is singular to working precision there.
    if (sigma[k] <= kSingularValueFloor * sigma[5]) continue;
    double others = 1.0;
    for (int l = first; l < 6; ++l) {
      if (l != k) others *= sigma[l];
    }
    weight.noalias() +=
        (others / sigma[k]) * eigen.eigenvectors().col(k) * eigen.eigenvectors().col(k).transpose();
  }
  product_gradient_.noalias() = weight * jacobian_;
  // ad(V)ᵀ g for V = (ω, v), g = (g_ω, g_v): (g_ω × ω + g_v × v, g_v × ω).
  Vector6d accumulated = Vector6d::Zero();
  for (int i = 0; i < n; ++i) {
    gradient_[i] = accumulated.dot(jacobian_.col(i));
    const Eigen::Vector3d w = jacobian_.col(i).head<3>(), v = jacobian_.col(i).tail<3>();
    const Eigen::Vector3d g_w = product_gradient_.col(i).head<3>();
    const Eigen::Vector3d g_v = product_gradient_.col(i).tail<3>();
    accumulated.head<3>() += g_w.cross(w) + g_v.cross(v);
    accumulated.tail<3>() += g_v.cross(w);
  }
}

bool PostureWorkspace::descend(const Robot& robot, PostureKind kind,
                               const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (kind == PostureKind::kNone) return false;
  cost_gradient(robot, kind, q);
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
