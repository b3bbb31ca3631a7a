// `screwik info` and the options every command takes for a tree: the text and JSON listings,
// the error that points to info, the chain note on stderr, --tool and --base-pose.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "screwik/kinematic_tree.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik_process.hpp"

namespace screwik::test {
namespace {

using ::testing::HasSubstr;

const std::string kRobots = std::string(SCREWIK_TEST_DATA_DIR) + "/robots/";

TEST(InfoCommand, TextListsTheTreeTheChainAndTheLeaves) {
  const ProcessResult run =
      run_screwik({"info", "--robot", kRobots + "ur5_robot.urdf", "--tip", "tool0"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("robot 'ur5' (lengths in m): 11 links, 10 joints"));
  EXPECT_THAT(run.out, HasSubstr("  shoulder_link (shoulder_pan_joint)\n"));
  EXPECT_THAT(run.out, HasSubstr("  shoulder_pan_joint: revolute, base_link -> shoulder_link, "
                                 "axis [0, 0, 1], limits [-6.28319, 6.28319], chain joint 1\n"));
  EXPECT_THAT(run.out, HasSubstr("  world_joint: fixed, world -> base_link\n"));
  EXPECT_THAT(run.out, HasSubstr("chain: world -> tool0, 6 dof (shoulder_pan_joint, "));
  EXPECT_THAT(run.out, HasSubstr("length scale L = "));
  EXPECT_THAT(run.out, HasSubstr("leaves (tips for --tip): base, ee_link, tool0\n"));
}

TEST(InfoCommand, JsonWithoutATipListsTheLeavesAndNoChain) {
  const ProcessResult run =
      run_screwik({"info", "--robot", kRobots + "baxter.urdf", "--format", "json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  EXPECT_TRUE(info.at("chain").is_null());
  EXPECT_EQ(info.at("leaves").size(), 29u);
  EXPECT_EQ(info.at("links").size(), info.at("joints").size() + 1);
  bool found = false;
  for (const auto& leaf : info.at("leaves")) found = found || leaf == "left_gripper";
  EXPECT_TRUE(found) << info.at("leaves").dump();
}

TEST(InfoCommand, JsonWithATipHoldsTheChainAndTheRestValues) {
  const ProcessResult run = run_screwik(
      {"info", "--robot", kRobots + "panda.urdf", "--tip", "panda_hand", "--format", "json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  EXPECT_EQ(info.at("chain").at("dof"), 7);
  EXPECT_EQ(info.at("chain").at("tip"), "panda_hand");
  for (const auto& joint : info.at("joints")) {
    if (joint.at("name") == "panda_finger_joint1") {
      EXPECT_EQ(joint.at("rest"), 0.0);
      EXPECT_TRUE(joint.at("chain_index").is_null());
    }
    if (joint.at("name") == "panda_joint3") EXPECT_EQ(joint.at("chain_index"), 2);
  }
}

TEST(InfoCommand, SeveralLeavesErrorPointsToInfo) {
  const ProcessResult run = run_screwik({"fk", "--robot", kRobots + "baxter.urdf", "--q", "0 0 0"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("29 leaf links"));
  EXPECT_THAT(run.err, HasSubstr("`screwik info` lists the tree"));
}

TEST(InfoCommand, TheChainTakenWithoutATipIsNamedOnStderr) {
  const ProcessResult run =
      run_screwik({"fk", "--robot", kRobots + "z1.urdf", "--q", "0 0 0 0 0 0 0", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.err, HasSubstr("screwik: chain from link 'world' to link 'gripperMover' "
                                 "(joints joint1, joint2, joint3, joint4, joint5, joint6, "
                                 "jointGripper)"));
  const ProcessResult named =
      run_screwik({"fk", "--robot", kRobots + "z1.urdf", "--tip", "link06", "--q", "0 0 0 0 0 0"});
  ASSERT_EQ(named.exit_code, 0) << named.err;
  EXPECT_EQ(named.err, "");
}

TEST(InfoCommand, ToolAndBasePoseOffsetTheForwardKinematics) {
  const std::string tool = "0.01 0 0.1 0.9238795325112867 0 0.3826834323650898 0";
  const std::string base = "1 2 0.5 0 0 0 1";
  const ProcessResult run = run_screwik({"fk", "--robot", "ur5", "--q", "0.1 0.2 0.3 0.4 0.5 0.6",
                                         "--tool", tool, "--base-pose", base, "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  PoseVector t, b;
  t << 0.01, 0, 0.1, 0.9238795325112867, 0, 0.3826834323650898, 0;
  b << 1, 2, 0.5, 0, 0, 0, 1;
  const Robot robot = builtin_robot("ur5").with_tool(t).with_base(b);
  Eigen::VectorXd q(6);
  q << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  const Eigen::Matrix4d expected = forward_kinematics(robot, q);
  const nlohmann::json pose = nlohmann::json::parse(run.out).at("pose");
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(pose[r][c].get<double>(), expected(r, c), 1e-9);
  }
  const ProcessResult bad =
      run_screwik({"fk", "--robot", "ur5", "--q", "0 0 0 0 0 0", "--tool", "0 0 0 2 0 0 0"});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_THAT(bad.err, HasSubstr("--tool: the quaternion [2, 0, 0, 0] has norm 2"));
  EXPECT_THAT(bad.err, HasSubstr("not rigid"));
}

}  // namespace
}  // namespace screwik::test
