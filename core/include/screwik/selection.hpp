// How the Solver chooses among the converged solutions it finds (TRAC-IK's solve types Speed,
// Distance, Manip1 and Manip2), and the Jacobian measures two of the criteria rank by.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "screwik/robot.hpp"
#include "screwik/workspace.hpp"

namespace screwik {

enum class Selection {
  kFirst,           // the first solution that converges (no search)
  kClosest,         // the one nearest the seed by solution_distance (joint_configuration.hpp)
  kManipulability,  // the largest √det(JJᵀ) of the scaled body Jacobian
  kCondition,       // the largest σ_min/σ_max of the scaled body Jacobian
  kCustom,          // the least SearchHooks::cost (search.hpp); reported, never chosen by name
};

// "first", "closest", "manipulability", "condition", "custom".
const char* to_string(Selection selection);
// The selection of that name, one a caller can choose (not "custom", which a cost hook makes);
// nullopt for any other text.
std::optional<Selection> parse_selection(std::string_view name);
// The name of every selection a caller can choose, in the order of the enum (for option checks
// and error messages).
std::vector<std::string> selection_names();

// Measures of the body Jacobian at the tool with its linear rows divided by L
// (Robot::length_scale), so that neither the model's length unit nor its base frame changes them.
// Over its r = min(6, n) largest singular values σ_1 ≥ … ≥ σ_r: manipulability = σ_1⋯σ_r (√det(JJᵀ)
// for n ≥ 6, √det(JᵀJ) below), inverse_condition = σ_r/σ_1 (0 at a singularity of the chain, 1 when
// isotropic).
struct JacobianMeasures {
  double manipulability = 0.0;
  double inverse_condition = 0.0;
};

// The measures at q (robot.dof() entries, not checked: the hot path). Runs forward_kinematics into
// ws; allocates nothing.
JacobianMeasures jacobian_measures(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q,
                                   Workspace& ws);

}  // namespace screwik
