// Scratch space of the native backends, sized once for a robot.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <vector>

#include "fixed_capacity.hpp"
#include "joint_groups.hpp"
#include "newton_step.hpp"
#include "screwik/backend.hpp"
#include "screwik/robot.hpp"
#include "screwik/workspace.hpp"

namespace screwik::native {

// Throws InputError when the robot has more joints than the native backends hold.
void check_native_dof(const Robot& robot, const std::string& backend);

class NativeWorkspace : public BackendWorkspace {
 public:
  explicit NativeWorkspace(const Robot& robot);

  std::vector<JointGroup> groups;  // Algorithm 1, line 1: fixed by the robot
  DofVector q, q_best, q_newton, q_iccd, gradient;
  NewtonCandidates newton;
  // iccd_pass's own candidates (it runs inside NICCD's iterations).
  DofVector group_newton, group_sweep;
  NewtonCandidates group_candidates;
  DofMatrix hessian;
  NewtonSolvers newton_solvers;
  SpaceJacobian jacobian;
  // Full U: its 6 rows are fixed, so a thin U of fewer than 6 columns cannot be held (Eigen
  // asserts); nr uses the first min(6, dof) columns only.
  Eigen::JacobiSVD<SpaceJacobian> svd;
  std::vector<Eigen::Matrix4d> suffix;  // compute_suffixes, for the coordinate sweeps
};

}  // namespace screwik::native
