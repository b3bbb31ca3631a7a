// A secondary objective for redundant arms, minimised in the null space of the goal once the goal
// is met (docs/tracking.md): the distance to a preferred configuration weighted by 1/range²
// (Liégeois' joint-limit measure), or the manipulability of selection.hpp, to be increased.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "screwik/robot.hpp"
#include "screwik/workspace.hpp"

namespace screwik {

enum class PostureKind {
  kNone,            // no secondary objective
  kPreferred,       // (1/n) Σ w_i (θ_i − c_i)², to decrease
  kManipulability,  // σ_1⋯σ_r of the scaled body Jacobian (jacobian_measures), to increase
};
// "none", "preferred", "manipulability".
const char* to_string(PostureKind kind);
// The kind of that name; nullopt for any other text.
std::optional<PostureKind> parse_posture_kind(std::string_view name);
// Every kind's name, in the order of the enum (for option checks and error messages).
std::vector<std::string> posture_kind_names();

struct PostureOptions {
  PostureKind kind = PostureKind::kNone;
  // kPreferred: the configuration c; empty means the middle of the limits (0 without limits).
  Eigen::VectorXd preferred;
  // kPreferred: the weights w_i ≥ 0; empty means 1/(upper − lower)², 0 for a joint without limits
  // (Liégeois' measure is then (1/n) Σ ((θ_i − c_i)/range_i)²).
  Eigen::VectorXd weights;
  // The null-space steps tried at most after the goal is met.
  int max_steps = 30;

  // Empty when valid, else the first rule broken (option_check.hpp): max_steps ≥ 0, preferred
  // values finite, weights finite and ≥ 0.
  std::string problem() const;
};

// Empty when `options` fit `robot`, else what is wrong, naming the field: problem(), or a
// preferred or weights vector that is neither empty nor of robot.dof() values.
std::string posture_problem(const Robot& robot, const PostureOptions& options);

// The scratch of the posture steps for one robot; after construction nothing here allocates.
class PostureWorkspace {
 public:
  explicit PostureWorkspace(const Robot& robot);

  // Takes c and w from `options` (or their defaults); options must have no posture_problem.
  void prepare(const Robot& robot, const PostureOptions& options);

  // The cost to decrease at q: kPreferred the weighted distance, kManipulability −σ_1⋯σ_r,
  // kNone 0. Allocates nothing.
  double cost(const Robot& robot, PostureKind kind, const Eigen::Ref<const Eigen::VectorXd>& q);

  // ∇cost at q (per radian, or per length unit of a prismatic joint), analytic for every kind, as a
  // reference into this workspace. kManipulability's leaves out the terms of singular values
  // below 1e-8 σ_1, so it is 0 at a singularity, where σ_1⋯σ_r is not differentiable. Allocates
  // nothing.
  const Eigen::VectorXd& cost_gradient(const Robot& robot, PostureKind kind,
                                       const Eigen::Ref<const Eigen::VectorXd>& q);

  // `direction` = −N ∇cost at q, N the projector onto the null space of the 6×n space Jacobian
  // (linear rows divided by L): to first order a move along it keeps the tool's pose. Returns
  // false when that projection vanishes (no self-motion lowers the cost, e.g. a 6-joint arm away
  // from singularities). Allocates nothing.
  bool descend(const Robot& robot, PostureKind kind, const Eigen::Ref<const Eigen::VectorXd>& q);

  Eigen::VectorXd direction, trial;

 private:
  // ∂(σ_1⋯σ_r)/∂q into gradient_ (forward_kinematics into kinematics_, J̃ into jacobian_).
  void manipulability_gradient(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q);

  Eigen::VectorXd centre_, weights_, gradient_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian_, product_gradient_;
  Workspace kinematics_;
};

}  // namespace screwik
