// The groups of Algorithm 1, line 1: a single revolute joint, a single prismatic joint, a run of
// consecutive parallel revolute joints (|ω_i × ω_j| ≤ 1e-9; anti-parallel axes count, the sign
// folded into the joint variable by the screw itself), or a run of consecutive prismatic joints.
#pragma once

#include <vector>

#include "screwik/robot.hpp"

namespace screwik::native {

enum class GroupKind { kRevolute, kPrismatic, kParallelRevolute, kPrismaticRun };

struct JointGroup {
  GroupKind kind;
  int first;  // index of the group's first joint
  int size;   // number of consecutive joints
};

std::vector<JointGroup> find_joint_groups(const Robot& robot);

}  // namespace screwik::native
