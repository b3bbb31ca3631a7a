// One pass of the improved cyclic coordinate descent, Algorithm 1: every group in turn, single
// joints by their closed-form update, runs of parallel revolute or prismatic joints by the inner
// loop of lines 8–43, which takes the group's Newton step when its Hessian block is positive
// definite and otherwise the better of the Newton step and a coordinate sweep over the group.
#pragma once

#include "native_workspace.hpp"
#include "newton_step.hpp"
#include "screwik/backends/native.hpp"
#include "screwik/deadline.hpp"
#include "screwik/objective.hpp"

namespace screwik::native {

// Lines 8–43 for one group of two or more joints: the inner loop, capped at
// max_inner, ends when a comparison step moves the group less than ε_ca, or once `deadline` has
// passed (tested before every inner step but the first). Never raises f. Returns the inner steps
// taken.
int iccd_update_group(const Objective& objective, const NiccdOptions& parameters,
                      const JointGroup& group, Eigen::Ref<Eigen::VectorXd> q, NativeWorkspace& ws,
                      const Deadline& deadline = {});

// Moves q by one ICCD pass. f(q) never increases: a Newton step that would raise it is replaced
// by the comparison branch (lines 19–32), whose coordinate sweep cannot raise it. Once `deadline`
// has passed the pass ends after its current inner step (a single joint's update or one step of
// a group's inner loop), so that a passed deadline costs at most one inner step. Returns the inner
// steps taken.
int iccd_pass(const Objective& objective, const NiccdOptions& parameters,
              Eigen::Ref<Eigen::VectorXd> q, NativeWorkspace& ws, const Deadline& deadline = {});

}  // namespace screwik::native
