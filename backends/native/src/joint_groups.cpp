#include "joint_groups.hpp"

namespace screwik::native {

std::vector<JointGroup> find_joint_groups(const Robot& robot) {
  constexpr double kParallel = 1e-9;
  std::vector<JointGroup> groups;
  int i = 0;
  while (i < robot.dof()) {
    const Joint& head = robot.joint(i);
    int end = i + 1;
    while (end < robot.dof()) {
      const Joint& next = robot.joint(end);
      const bool same_run =
          head.is_prismatic()
              ? next.is_prismatic()
              : next.is_revolute() && head.omega.cross(next.omega).norm() <= kParallel;
      if (!same_run) break;
      ++end;
    }
    const int size = end - i;
    GroupKind kind;
    if (head.is_prismatic()) {
      kind = size == 1 ? GroupKind::kPrismatic : GroupKind::kPrismaticRun;
    } else {
      kind = size == 1 ? GroupKind::kRevolute : GroupKind::kParallelRevolute;
    }
    groups.push_back({kind, i, size});
    i = end;
  }
  return groups;
}

}  // namespace screwik::native
