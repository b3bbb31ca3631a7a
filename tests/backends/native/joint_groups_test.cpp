#include "joint_groups.hpp"

#include <gtest/gtest.h>

#include "screwik/model_file.hpp"

namespace screwik::native {
namespace {

std::vector<std::pair<int, int>> spans(const std::vector<JointGroup>& groups) {
  std::vector<std::pair<int, int>> out;
  for (const JointGroup& g : groups) out.emplace_back(g.first, g.size);
  return out;
}

TEST(JointGroups, Ur5HasItsThreeParallelShoulderElbowWristJointsAsOneGroup) {
  // The paper's own example (Section 3.3.4): {θ1}, {θ2, θ3, θ4}, {θ5}, {θ6}.
  const auto groups = find_joint_groups(builtin_robot("ur5"));
  EXPECT_EQ(spans(groups), (std::vector<std::pair<int, int>>{{0, 1}, {1, 3}, {4, 1}, {5, 1}}));
  EXPECT_EQ(groups[1].kind, GroupKind::kParallelRevolute);
  EXPECT_EQ(groups[0].kind, GroupKind::kRevolute);
}

TEST(JointGroups, CartesianRobotIsOnePrismaticRun) {
  const auto groups = find_joint_groups(builtin_robot("3p"));
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].kind, GroupKind::kPrismaticRun);
  EXPECT_EQ(groups[0].size, 3);
}

TEST(JointGroups, ScaraSplitsAtItsPrismaticJoint) {
  const auto groups = find_joint_groups(builtin_robot("scara"));
  EXPECT_EQ(spans(groups), (std::vector<std::pair<int, int>>{{0, 2}, {2, 1}, {3, 1}}));
  EXPECT_EQ(groups[1].kind, GroupKind::kPrismatic);
}

TEST(JointGroups, AntiParallelAxesCountAsParallelAndSkewOnesDoNot) {
  std::vector<Joint> joints = {
      Joint::revolute("a", {0, 0, 1}, {0, 0, 0}),
      Joint::revolute_through("b", {0, 0, -1}, {100, 0, 0}),
      Joint::revolute_through("c", {0, 0, 1}, {200, 0, 0}),
      Joint::revolute_through("d", Eigen::Vector3d(0, 1e-6, 1).normalized(), {300, 0, 0}),
      Joint::prismatic("e", Eigen::Vector3d(1, 1, 0).normalized()),
      Joint::prismatic("f", {1, 0, 0})};
  const Robot robot("mixed", joints, Eigen::Matrix4d::Identity());
  EXPECT_EQ(spans(find_joint_groups(robot)),
            (std::vector<std::pair<int, int>>{{0, 3}, {3, 1}, {4, 2}}));
}

}  // namespace
}  // namespace screwik::native
