#include "newton_step.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace screwik::native {
namespace {

// The candidates of NewtonCandidates for the system H·step = −g.
void compute_candidates(const DofMatrix& H, const DofVector& g, NewtonMode mode,
                        NewtonSolvers& solvers, NewtonCandidates& out) {
  if (mode == NewtonMode::kSafeguarded) {
    solvers.cholesky.compute(H);
    if (solvers.cholesky.info() == Eigen::Success && solvers.cholesky.rcond() > 1e-8) {
      out.step = g;
      solvers.cholesky.solveInPlace(out.step);
      out.step = -out.step;
      out.descent = out.step;
      out.positive_definite = true;
      out.negative_curvature = false;
      return;
    }
  }
  Eigen::SelfAdjointEigenSolver<DofMatrix>& eigen = solvers.eigen;
  eigen.compute(H);
  const auto& values = eigen.eigenvalues();
  const auto& vectors = eigen.eigenvectors();
  const double largest = values.cwiseAbs().maxCoeff();
  const double threshold = 1e-12 * largest;
  const double floor = 1e-8 * largest;
  const DofVector projected = vectors.transpose() * g;
  DofVector scaled(projected.size());
  out.positive_definite = largest > 0.0;
  for (Eigen::Index k = 0; k < projected.size(); ++k) {
    out.positive_definite = out.positive_definite && values[k] > threshold;
    if (mode == NewtonMode::kPseudoinverse) {
      scaled[k] = std::abs(values[k]) > threshold ? projected[k] / values[k] : 0.0;
    } else {
      scaled[k] = std::abs(values[k]) > floor ? projected[k] / std::abs(values[k]) : 0.0;
    }
  }
  out.step.noalias() = -(vectors * scaled);
  out.negative_curvature = false;
  if (mode == NewtonMode::kPseudoinverse || largest == 0.0) return;
  for (Eigen::Index k = 0; k < projected.size(); ++k) {
    scaled[k] = projected[k] / std::max(std::abs(values[k]), floor);
  }
  out.descent.noalias() = -(vectors * scaled);
  // Eigenvalues are sorted increasingly: column 0 is the most negative curvature.
  out.negative_curvature = values[0] < -floor;
  if (out.negative_curvature) {
    out.curvature = vectors.col(0);
    if (out.curvature.dot(g) > 0.0) out.curvature = -out.curvature;
  }
}

// Backtracks from α = 1 (kPseudoinverse: takes α = 1); returns whether f went below f_q.
bool backtrack(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& q, double f_q,
               const Eigen::Ref<const Eigen::VectorXd>& step, int first, NewtonMode mode,
               Eigen::Ref<Eigen::VectorXd> q_out, Workspace& ws, double& f_out) {
  const Robot& robot = objective.robot();
  double alpha = 1.0;
  for (int halving = 0; halving <= 10; ++halving, alpha *= 0.5) {
    q_out = q;
    q_out.segment(first, step.size()) += alpha * step;
    normalize(robot, q_out.segment(first, step.size()), first);
    f_out = objective.value(q_out, ws);
    if (mode == NewtonMode::kPseudoinverse || f_out < f_q) return true;
  }
  return false;
}

}  // namespace

void newton_step(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q, int first,
                 const Eigen::Ref<const Eigen::MatrixXd>& H,
                 const Eigen::Ref<const Eigen::VectorXd>& g, NewtonMode mode,
                 NewtonSolvers& solvers, NewtonCandidates& out) {
  // The system A = DHD, b = Dg in the joint variables divided by D (D = L for prismatic joints,
  // 1 for revolute ones; kPseudoinverse: D = 1 and no joint held, eq. 10 as printed).
  DofMatrix& A = solvers.system;
  DofVector& b = solvers.rhs;
  DofVector& scale = solvers.scale;
  const Eigen::Index n = g.size();
  const bool safeguarded = mode == NewtonMode::kSafeguarded;
  scale.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const bool prismatic = robot.joint(first + static_cast<int>(k)).is_prismatic();
    scale[k] = safeguarded && prismatic ? robot.length_scale() : 1.0;
  }
  A.noalias() = scale.asDiagonal() * H * scale.asDiagonal();
  b.noalias() = scale.asDiagonal() * g;
  // A held joint gets the row of the identity and b = 0: its step is 0 and the others' step
  // solves the free joints' block alone. Held are the joints on a limit that −g pushes out, then
  // those that the step itself pushes out (the coupling can do that against the gradient); each
  // round holds one joint more, so there are at most n + 1.
  std::array<bool, kMaxNativeDof> held{};
  const auto hold = [&](Eigen::Index k) {
    held[static_cast<std::size_t>(k)] = true;
    A.row(k).setZero();
    A.col(k).setZero();
    A(k, k) = 1.0;
    b[k] = 0.0;
  };
  const auto leaves = [&](Eigen::Index k, double direction) {
    const int joint = first + static_cast<int>(k);
    return safeguarded && !held[static_cast<std::size_t>(k)] &&
           leaves_limits(robot.joint(joint), q[joint], direction);
  };
  for (Eigen::Index k = 0; k < n; ++k) {
    if (leaves(k, -g[k])) hold(k);
  }
  bool held_more = true;
  while (held_more) {
    compute_candidates(A, b, mode, solvers, out);
    held_more = false;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!leaves(k, out.step[k])) continue;
      hold(k);
      held_more = true;
    }
  }
  out.step.array() *= scale.array();
  if (!safeguarded) return;
  out.descent.array() *= scale.array();
  if (out.negative_curvature) out.curvature.array() *= scale.array();
}

double take_newton_step(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& q,
                        double f_q, const NewtonCandidates& candidates, int first, NewtonMode mode,
                        Eigen::Ref<Eigen::VectorXd> q_out, Workspace& ws) {
  double f = f_q;
  if (backtrack(objective, q, f_q, candidates.step, first, mode, q_out, ws, f)) return f;
  if (backtrack(objective, q, f_q, candidates.descent, first, mode, q_out, ws, f)) return f;
  if (candidates.negative_curvature &&
      backtrack(objective, q, f_q, candidates.curvature, first, mode, q_out, ws, f)) {
    return f;
  }
  q_out = q;
  return objective.value(q_out, ws);
}

}  // namespace screwik::native
