#include "screwik/selection.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "screwik/product_of_exponentials.hpp"

namespace screwik {
namespace {

constexpr struct {
  Selection selection;
  const char* name;
} kNames[] = {{Selection::kFirst, "first"},
              {Selection::kClosest, "closest"},
              {Selection::kManipulability, "manipulability"},
              {Selection::kCondition, "condition"}};

}  // namespace

const char* to_string(Selection selection) {
  if (selection == Selection::kCustom) return "custom";
  for (const auto& entry : kNames) {
    if (entry.selection == selection) return entry.name;
  }
  return "unknown";
}

std::optional<Selection> parse_selection(std::string_view name) {
  for (const auto& entry : kNames) {
    if (name == entry.name) return entry.selection;
  }
  return std::nullopt;
}

std::vector<std::string> selection_names() {
  std::vector<std::string> names;
  for (const auto& entry : kNames) names.emplace_back(entry.name);
  return names;
}

JacobianMeasures jacobian_measures(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q,
                                   Workspace& ws) {
  const Eigen::Matrix4d& pose = forward_kinematics(robot, q, ws);
  const Eigen::Matrix3d Rt = pose.topLeftCorner<3, 3>().transpose();
  const Eigen::Vector3d p = pose.topRightCorner<3, 1>();
  const double inverse_length = 1.0 / robot.length_scale();
  // JJᵀ of the scaled body Jacobian, column by column: a body column is Ad(T⁻¹) S'_i =
  // (Rᵀω, Rᵀ(v + ω × p)). Its nonzero eigenvalues are the squared singular values of J.
  Matrix6d gram = Matrix6d::Zero();
  Vector6d column;
  for (const Vector6d& screw : ws.space_screws) {
    const Eigen::Vector3d w = screw.head<3>();
    column.head<3>() = Rt * w;
    column.tail<3>() = inverse_length * (Rt * (screw.tail<3>() + w.cross(p)));
    gram.noalias() += column * column.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(gram, Eigen::EigenvaluesOnly);
  const Vector6d& squared = eigen.eigenvalues();  // ascending
  const int rank = std::min(6, robot.dof());
  JacobianMeasures measures;
  measures.manipulability = 1.0;
  for (int k = 6 - rank; k < 6; ++k)
    measures.manipulability *= std::sqrt(std::max(squared[k], 0.0));
  const double largest = std::sqrt(std::max(squared[5], 0.0));
  const double smallest = std::sqrt(std::max(squared[6 - rank], 0.0));
  measures.inverse_condition = largest > 0.0 ? smallest / largest : 0.0;
  return measures;
}

}  // namespace screwik
