// The targets file: written then read back exactly, and every malformed input an InputError that
// names the file, the target and the field.
#include "screwik/target_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "screwik/error.hpp"
#include "screwik/model_file.hpp"

namespace screwik {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("screwik_target_file_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string file_with(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

std::string read_error(const std::string& path, const Robot& robot, bool orthonormalize = false) {
  try {
    read_target_file(path, robot, orthonormalize);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}

constexpr char kIdentity[] = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";

TEST(TargetFile, WrittenThenReadBackExactly) {
  const Robot robot = builtin_robot("3r");
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  const double c = std::cos(0.1), s = std::sin(0.1);
  pose.topLeftCorner<2, 2>() << c, -s, s, c;
  pose.topRightCorner<3, 1>() << 1.0 / 3.0, -1e-17, 123456.789;
  Eigen::VectorXd seed(3);
  seed << 0.1, -2.0 / 7.0, 3.0;
  const std::vector<Target> targets = {{pose, seed, std::nullopt},
                                       {Eigen::Matrix4d::Identity(), std::nullopt, std::nullopt}};
  const std::string path = temp_path("round_trip.json");
  write_target_file(path, targets);

  const TargetFile file = read_target_file(path, robot, false);
  ASSERT_EQ(file.targets.size(), 2u);
  EXPECT_EQ(file.targets[0].pose, pose);
  ASSERT_TRUE(file.targets[0].seed.has_value());
  EXPECT_EQ(*file.targets[0].seed, seed);
  EXPECT_EQ(file.targets[1].pose, Eigen::Matrix4d::Identity());
  EXPECT_FALSE(file.targets[1].seed.has_value());
  EXPECT_EQ(file.largest_projection_target, -1);
  std::filesystem::remove(path);
}

// Writes `file`'s targets to `name` and reads them back: every goal's fields come back equal.
void expect_written_back_exactly(const TargetFile& file, const Robot& robot, const char* name) {
  const std::string written = temp_path(name);
  write_target_file(written, file.targets);
  const TargetFile again = read_target_file(written, robot, false);
  ASSERT_EQ(again.targets.size(), file.targets.size());
  for (std::size_t k = 0; k < file.targets.size(); ++k) {
    const Goal a = file.targets[k].goal_to_reach(), b = again.targets[k].goal_to_reach();
    EXPECT_EQ(a.kind(), b.kind()) << k;
    EXPECT_EQ(a.pose(), b.pose()) << k;
    EXPECT_EQ(a.tool_axis(), b.tool_axis()) << k;
    EXPECT_EQ(a.base_direction(), b.base_direction()) << k;
    EXPECT_EQ(a.bounds(), b.bounds()) << k;
    EXPECT_EQ(a.weights(), b.weights()) << k;
    EXPECT_EQ(a.error_frame(), b.error_frame()) << k;
  }
  std::filesystem::remove(written);
}

TEST(TargetFile, EveryGoalIsReadAndWrittenBackExactly) {
  const Robot robot = builtin_robot("3r");
  const std::string path =
      file_with("goals.json",
                std::string("{\"targets\": [{\"pose\": ") + kIdentity + ", \"goal\": \"pose\"}, " +
                    "{\"position\": [1, 2, 3], \"seed\": [0.1, 0.2, 0.3]}, " +
                    "{\"rotation\": [[0,-1,0],[1,0,0],[0,0,1]], \"goal\": \"orientation\"}, " +
                    "{\"position\": [4, 5, 6], \"axis\": [0, 0, 1], \"direction\": [0, 1, 0], " +
                    "\"goal\": \"axis\"}]}");
  const TargetFile file = read_target_file(path, robot, false);
  ASSERT_EQ(file.targets.size(), 4u);
  EXPECT_FALSE(file.targets[0].goal.has_value());
  EXPECT_EQ(file.targets[0].goal_to_reach().kind(), GoalKind::kPose);
  const Goal position = file.targets[1].goal_to_reach();
  EXPECT_EQ(position.kind(), GoalKind::kPosition);
  EXPECT_EQ(position.position(), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(file.targets[1].seed.has_value());
  const Goal orientation = file.targets[2].goal_to_reach();
  EXPECT_EQ(orientation.kind(), GoalKind::kOrientation);
  EXPECT_EQ(orientation.rotation()(1, 0), 1.0);
  const Goal axis = file.targets[3].goal_to_reach();
  EXPECT_EQ(axis.kind(), GoalKind::kAxis);
  EXPECT_EQ(axis.position(), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(axis.tool_axis(), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(axis.base_direction(), Eigen::Vector3d::UnitY());

  expect_written_back_exactly(file, robot, "goals_written.json");
  std::filesystem::remove(path);
}

TEST(TargetFile, BoundedAndWeightedGoalsAreReadAndWrittenBackExactly) {
  const Robot robot = builtin_robot("3r");
  const std::string path =
      file_with("log_goals.json",
                std::string("{\"targets\": [{\"pose\": ") + kIdentity +
                    ", \"bounds\": [0.002, 0.002, 0.5, 0, 0, null], \"goal\": \"bounded\"}, " +
                    "{\"pose\": " + kIdentity +
                    ", \"bounds\": [1, 1, 1, \"inf\", 0, 0], \"bounds_frame\": \"base\"}, " +
                    "{\"pose\": " + kIdentity + ", \"weights\": [1, 1, 1, 1, 1, 0]}, " +
                    "{\"pose\": " + kIdentity +
                    ", \"weights\": [2, 0, 1, 0.5, 1, 1], \"weights_frame\": \"base\", " +
                    "\"goal\": \"weighted\"}]}");
  const TargetFile file = read_target_file(path, robot, false);
  ASSERT_EQ(file.targets.size(), 4u);
  constexpr double kFree = std::numeric_limits<double>::infinity();
  const Goal tool_box = file.targets[0].goal_to_reach();
  EXPECT_EQ(tool_box.kind(), GoalKind::kBounded);
  EXPECT_EQ(tool_box.error_frame(), ErrorFrame::kTool);
  EXPECT_EQ(tool_box.bounds(), (Vector6d() << 0.002, 0.002, 0.5, 0, 0, kFree).finished());
  const Goal base_box = file.targets[1].goal_to_reach();
  EXPECT_EQ(base_box.error_frame(), ErrorFrame::kBase);
  EXPECT_EQ(base_box.bounds()[3], kFree);
  const Goal free_yaw = file.targets[2].goal_to_reach();
  EXPECT_EQ(free_yaw.kind(), GoalKind::kWeighted);
  EXPECT_EQ(free_yaw.weights(), (Vector6d() << 1, 1, 1, 1, 1, 0).finished());
  EXPECT_EQ(free_yaw.error_frame(), ErrorFrame::kTool);
  EXPECT_EQ(file.targets[3].goal_to_reach().error_frame(), ErrorFrame::kBase);

  expect_written_back_exactly(file, robot, "log_goals_written.json");
  std::filesystem::remove(path);
}

TEST(TargetFile, WriteToAnUnwritablePathIsAnInputError) {
  EXPECT_THROW(write_target_file("/nonexistent-dir/targets.json", {}), InputError);
}

TEST(TargetFile, OrthonormalizeProjectsAndReportsTheLargestMove) {
  const Robot robot = builtin_robot("3r");
  const std::string path = file_with(
      "orthonormalize.json", std::string("{\"targets\": [{\"pose\": ") + kIdentity +
                                 "}, {\"pose\": [[1.001,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]}");
  EXPECT_THAT(read_error(path, robot), AllOf(HasSubstr(path), HasSubstr("target 2"),
                                             HasSubstr("SO(3)"), HasSubstr("--orthonormalize")));
  const TargetFile file = read_target_file(path, robot, true);
  EXPECT_EQ(file.largest_projection_target, 1);
  EXPECT_NEAR(file.largest_projection, 0.001, 1e-9);
  EXPECT_TRUE(file.targets[1].pose.isIdentity(1e-12));
  std::filesystem::remove(path);
}

struct Malformed {
  const char* name;
  std::string text;
  std::vector<std::string> expected;  // substrings of the message besides the path
};

TEST(TargetFile, EveryMalformedInputNamesTheFileTheTargetAndTheField) {
  const Robot robot = builtin_robot("3r");
  const std::string pose = std::string("\"pose\": ") + kIdentity;
  const std::vector<Malformed> cases = {
      {"not_json", "{\"targets\": [", {"not valid JSON"}},
      {"no_targets", "{}", {"\"targets\""}},
      {"targets_not_array", "{\"targets\": 1}", {"\"targets\""}},
      {"unknown_top_key", "{\"targets\": [{" + pose + "}], \"extra\": 1}", {"'extra'"}},
      {"empty", "{\"targets\": []}", {"'targets' is empty"}},
      {"target_not_object", "{\"targets\": [{" + pose + "}, 3]}", {"target 2", "'pose'"}},
      {"unknown_target_key",
       "{\"targets\": [{" + pose + ", \"speed\": 1}]}",
       {"target 1", "'speed'"}},
      {"missing_pose", "{\"targets\": [{\"seed\": [0,0,0]}]}", {"target 1", "'pose'"}},
      {"pose_three_rows",
       "{\"targets\": [{\"pose\": [[1,0,0,0],[0,1,0,0],[0,0,1,0]]}]}",
       {"target 1", "'pose'", "4x4"}},
      {"pose_short_row",
       "{\"targets\": [{\"pose\": [[1,0,0,0],[0,1,0],[0,0,1,0],[0,0,0,1]]}]}",
       {"target 1", "'pose'", "4x4"}},
      {"pose_string_entry",
       "{\"targets\": [{\"pose\": [[1,0,0,\"x\"],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]}",
       {"target 1", "'pose'[0][3]", "must be a number"}},
      {"pose_number_overflow",
       "{\"targets\": [{\"pose\": [[1,0,0,1e999],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]}",
       {"target 1", "'pose[0][3]'", "out of the range of a double"}},
      {"pose_given_twice",
       "{\"targets\": [{" + pose + ", " + pose + "}]}",
       {"target 1", "'pose' is given twice"}},
      {"pose_last_row",
       "{\"targets\": [{\"pose\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]}]}",
       {"target 1", "last row"}},
      {"pose_reflection",
       "{\"targets\": [{\"pose\": [[-1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]}",
       {"target 1", "SO(3)"}},
      {"seed_not_array",
       "{\"targets\": [{" + pose + ", \"seed\": 0}]}",
       {"target 1", "'seed'", "array"}},
      {"seed_wrong_length",
       "{\"targets\": [{" + pose + ", \"seed\": [0,0]}]}",
       {"target 1", "'seed'", "2 values", "3 joints"}},
      {"seed_string_entry",
       "{\"targets\": [{" + pose + ", \"seed\": [0,\"a\",0]}]}",
       {"target 1", "'seed'[1]", "must be a number"}},
      {"axis_not_unit",
       "{\"targets\": [{\"position\": [1,2,3], \"axis\": [0,0,2], \"direction\": [0,0,1]}]}",
       {"target 1", "'axis'", "unit vector"}},
      {"direction_not_unit",
       "{\"targets\": [{\"position\": [1,2,3], \"axis\": [0,0,1], \"direction\": [0,0.5,0]}]}",
       {"target 1", "'direction'", "unit vector"}},
      {"axis_without_direction",
       "{\"targets\": [{\"position\": [1,2,3], \"axis\": [0,0,1]}]}",
       {"target 1", "'direction'"}},
      {"axis_without_position",
       "{\"targets\": [{\"axis\": [0,0,1], \"direction\": [0,0,1]}]}",
       {"target 1", "'position'"}},
      {"position_with_rotation",
       "{\"targets\": [{\"position\": [1,2,3], \"rotation\": [[1,0,0],[0,1,0],[0,0,1]]}]}",
       {"target 1", "'rotation'", "position-only"}},
      {"pose_with_position",
       "{\"targets\": [{" + pose + ", \"position\": [1,2,3]}]}",
       {"target 1", "'position'", "'pose'"}},
      {"position_short",
       "{\"targets\": [{\"position\": [1,2]}]}",
       {"target 1", "'position'", "3 numbers"}},
      {"rotation_reflection",
       "{\"targets\": [{\"rotation\": [[-1,0,0],[0,1,0],[0,0,1]]}]}",
       {"target 1", "'rotation'", "SO(3)"}},
      {"goal_disagrees",
       "{\"targets\": [{\"position\": [1,2,3], \"goal\": \"axis\"}]}",
       {"target 1", "'goal'", "\"axis\"", "\"position\""}},
      {"goal_unknown",
       "{\"targets\": [{" + pose + ", \"goal\": \"full\"}]}",
       {"target 1", "'goal'", "\"full\""}},
      {"bounds_and_weights",
       "{\"targets\": [{" + pose + ", \"bounds\": [1,1,1,0,0,0], \"weights\": [1,1,1,1,1,1]}]}",
       {"target 1", "'bounds' and 'weights'"}},
      {"bounds_without_pose",
       "{\"targets\": [{\"position\": [1,2,3], \"bounds\": [1,1,1,0,0,0]}]}",
       {"target 1", "'bounds'", "'pose'"}},
      {"bounds_short",
       "{\"targets\": [{" + pose + ", \"bounds\": [1,1,1,0,0]}]}",
       {"target 1", "'bounds'", "6 bounds"}},
      {"bounds_negative",
       "{\"targets\": [{" + pose + ", \"bounds\": [1,1,-1,0,0,0]}]}",
       {"target 1", "'bounds'[2]", ">= 0"}},
      {"bounds_word",
       "{\"targets\": [{" + pose + ", \"bounds\": [1,1,1,0,0,\"free\"]}]}",
       {"target 1", "'bounds'[5]", "must be a number"}},
      {"bounds_all_free",
       "{\"targets\": [{" + pose + ", \"bounds\": [null,null,null,null,null,null]}]}",
       {"target 1", "free"}},
      {"bounds_frame_unknown",
       "{\"targets\": [{" + pose + ", \"bounds\": [1,1,1,0,0,0], \"bounds_frame\": \"world\"}]}",
       {"target 1", "'bounds_frame'", "\"tool\" or \"base\""}},
      {"bounds_frame_alone",
       "{\"targets\": [{" + pose + ", \"bounds_frame\": \"tool\"}]}",
       {"target 1", "'bounds_frame'", "'bounds'"}},
      {"weights_null",
       "{\"targets\": [{" + pose + ", \"weights\": [1,1,1,1,1,null]}]}",
       {"target 1", "'weights'[5]", "must be a number"}},
      {"weights_all_zero",
       "{\"targets\": [{" + pose + ", \"weights\": [0,0,0,0,0,0]}]}",
       {"target 1", "all 0"}},
      {"weights_frame_alone",
       "{\"targets\": [{" + pose + ", \"weights_frame\": \"base\"}]}",
       {"target 1", "'weights_frame'", "'weights'"}},
      {"goal_bounded_without_bounds",
       "{\"targets\": [{" + pose + ", \"goal\": \"bounded\"}]}",
       {"target 1", "'goal'", "\"bounded\"", "\"pose\""}},
  };
  for (const Malformed& c : cases) {
    const std::string path = file_with(std::string(c.name) + ".json", c.text);
    const std::string message = read_error(path, robot);
    EXPECT_THAT(message, HasSubstr(path)) << c.name;
    for (const std::string& part : c.expected) {
      EXPECT_THAT(message, HasSubstr(part)) << c.name;
    }
    std::filesystem::remove(path);
  }
}

// Nesting up to 256 levels is parsed (and refused for its shape); deeper is an error naming the
// file, the target and the limit, and never an excerpt of the value (a recursive dump of 60,000
// levels overflowed the stack).
TEST(TargetFile, NestingDeeperThan256LevelsIsAnErrorNamingTheLimit) {
  const Robot robot = builtin_robot("3r");
  const auto goal_nested = [](std::size_t levels) {
    // The document and "targets", the target and its "goal" list make levels 1 to 3.
    return R"({"targets":[{"position":[1,2,3],"goal":)" + std::string(levels - 3, '[') +
           std::string(levels - 3, ']') + "}]}";
  };
  const std::string at_limit = file_with("deep256.json", goal_nested(256));
  EXPECT_THAT(read_error(at_limit, robot),
              AllOf(HasSubstr("target 1"), HasSubstr("'goal'"), Not(HasSubstr("nested"))));
  const std::string deep = file_with("deep.json", goal_nested(60003));
  const std::string message = read_error(deep, robot);
  EXPECT_THAT(message, AllOf(HasSubstr(deep), HasSubstr("target 1"),
                             HasSubstr("nested deeper than 256 levels")));
  EXPECT_LT(message.size(), 300u);
  std::filesystem::remove(at_limit);
  std::filesystem::remove(deep);
}

// A value quoted in an error is cut short, however long it is.
TEST(TargetFile, ValuesQuotedInErrorsAreCutShort) {
  const Robot robot = builtin_robot("3r");
  std::string list = "[0";
  for (int i = 1; i < 100000; ++i) list += ",0";
  list += "]";
  const std::string path =
      file_with("long.json", std::string(R"({"targets":[{"pose":)") + kIdentity +
                                 R"(,"bounds":[1,1,1,1,1,1],"bounds_frame":)" + list + "}]}");
  const std::string message = read_error(path, robot);
  EXPECT_THAT(message, AllOf(HasSubstr("bounds_frame"), HasSubstr("[0,0,0"), HasSubstr("...")));
  EXPECT_LT(message.size(), 300u);
  // nlohmann's own message quotes the token it stopped in: an unterminated string, 100 KB long.
  const std::string unterminated =
      file_with("unterminated.json", R"({"targets": ")" + std::string(100000, 'a'));
  const std::string syntax = read_error(unterminated, robot);
  EXPECT_THAT(syntax, AllOf(HasSubstr("not valid JSON"), HasSubstr("aaaa...")));
  EXPECT_LT(syntax.size(), 500u);
  std::filesystem::remove(path);
  std::filesystem::remove(unterminated);
}

TEST(TargetFile, MissingFileIsAnInputErrorNamingIt) {
  const Robot robot = builtin_robot("3r");
  const std::string path = temp_path("does_not_exist.json");
  EXPECT_THAT(read_error(path, robot), HasSubstr(path));
}

TEST(TargetFile, AcceptTargetPoseChecksTheRigidTransform) {
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  EXPECT_EQ(accept_target_pose(pose, false, "here").pose, pose);
  pose(0, 0) = std::nan("");
  EXPECT_THROW(accept_target_pose(pose, false, "here"), InputError);
  pose = Eigen::Matrix4d::Identity();
  pose(1, 1) = 1.0 + 2.0 * kRotationTolerance;
  EXPECT_THROW(accept_target_pose(pose, false, "here"), InputError);
  EXPECT_GT(accept_target_pose(pose, true, "here").projection_distance, 0.0);
}

}  // namespace
}  // namespace screwik
