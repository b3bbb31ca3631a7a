// `screwik fk`: the printed pose is the library's forward kinematics; user errors exit non-zero
// with one line on stderr.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>

#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik_process.hpp"
#include "support/random_robots.hpp"

namespace screwik::test {
namespace {

std::string joint_values_text(const Eigen::VectorXd& q) {
  std::string text;
  for (double value : q) {
    char item[32];
    std::snprintf(item, sizeof item, "%s%.17g", text.empty() ? "" : " ", value);
    text += item;
  }
  return text;
}

TEST(FkCommand, JsonPoseMatchesForwardKinematicsOfEveryBuiltinRobot) {
  std::mt19937_64 rng(7);
  for (const std::string& name : builtin_robot_names()) {
    const Robot robot = builtin_robot(name);
    const Eigen::VectorXd q = random_configuration(robot, rng);
    const ProcessResult run =
        run_screwik({"fk", "--robot", name, "--q", joint_values_text(q), "--json"});
    ASSERT_EQ(run.exit_code, 0) << name << ": " << run.err;
    const nlohmann::json doc = nlohmann::json::parse(run.out);
    ASSERT_TRUE(doc.is_object());
    ASSERT_EQ(doc.size(), 1u) << "exactly {\"pose\": ...}: " << run.out;
    const nlohmann::json& pose = doc.at("pose");
    ASSERT_EQ(pose.size(), 4u);
    const Eigen::Matrix4d expected = forward_kinematics(robot, q);
    for (int r = 0; r < 4; ++r) {
      ASSERT_EQ(pose[r].size(), 4u);
      for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(pose[r][c].get<double>(), expected(r, c), 1e-12 * robot.length_scale())
            << name << " (" << r << ", " << c << ")";
      }
    }
  }
}

// FK is defined everywhere, but a q outside the limits is worth a warning on stderr (exit 0).
TEST(FkCommand, WarnsWhenAJointIsOutsideItsLimits) {
  const ProcessResult outside = run_screwik({"fk", "--robot", "3p", "--q", "0 250 0"});
  EXPECT_EQ(outside.exit_code, 0) << outside.err;
  EXPECT_NE(outside.err.find("joint 2 ('d2')"), std::string::npos) << outside.err;
  EXPECT_NE(outside.err.find("outside its limits"), std::string::npos) << outside.err;
  const ProcessResult inside = run_screwik({"fk", "--robot", "3p", "--q", "0 150 0"});
  EXPECT_EQ(inside.exit_code, 0);
  EXPECT_EQ(inside.err.find("warning"), std::string::npos) << inside.err;
}

TEST(FkCommand, TextPoseIsFourRowsOfTheSamePose) {
  const Robot robot = builtin_robot("wam7r");
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(robot.dof(), -1.0, 1.2);
  const ProcessResult run = run_screwik({"fk", "--robot", "wam7r", "--q", joint_values_text(q)});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<std::string> rows = lines_of(run.out);
  ASSERT_EQ(rows.size(), 4u) << run.out;
  const Eigen::Matrix4d expected = forward_kinematics(robot, q);
  for (int r = 0; r < 4; ++r) {
    double v[4];
    ASSERT_EQ(std::sscanf(rows[r].c_str(), "%lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3]), 4);
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(v[c], expected(r, c), 1e-8 * robot.length_scale());
  }
}

TEST(FkCommand, ModelFileGivesTheSamePoseAsTheBuiltinName) {
  const Robot robot = builtin_robot("stanford");
  const std::filesystem::path file = test_directory() / "stanford.json";
  write_file(file, robot_to_json_text(robot));
  const std::string q = "0.3 -0.2 40 0.1 0.5 -0.7";
  const ProcessResult by_name = run_screwik({"fk", "--robot", "stanford", "--q", q, "--json"});
  const ProcessResult by_file = run_screwik({"fk", "--robot", file.string(), "--q", q, "--json"});
  ASSERT_EQ(by_file.exit_code, 0) << by_file.err;
  EXPECT_EQ(by_file.out, by_name.out);
}

TEST(FkCommand, UnknownRobotFailsListingTheBuiltinRobots) {
  const ProcessResult run = run_screwik({"fk", "--robot", "ur6", "--q", "0 0 0 0 0 0"});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_TRUE(run.out.empty());
  ASSERT_EQ(lines_of(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("ur6"), std::string::npos) << run.err;
  for (const std::string& name : builtin_robot_names()) {
    EXPECT_NE(run.err.find(" " + name), std::string::npos) << name << " missing: " << run.err;
  }
}

TEST(FkCommand, WrongJointCountFailsSayingHowManyJointsTheRobotHas) {
  const ProcessResult run = run_screwik({"fk", "--robot", "ur5", "--q", "0.1 0.2 0.3"});
  EXPECT_NE(run.exit_code, 0);
  ASSERT_EQ(lines_of(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("has 3 values"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("6 joints"), std::string::npos) << run.err;
}

TEST(FkCommand, NonNumericJointValueFailsNamingIt) {
  const ProcessResult run = run_screwik({"fk", "--robot", "3r", "--q", "0.1 abc 0.3"});
  EXPECT_NE(run.exit_code, 0);
  ASSERT_EQ(lines_of(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("'abc'"), std::string::npos) << run.err;
}

TEST(FkCommand, MissingOptionIsAUsageErrorOnOneLine) {
  const ProcessResult run = run_screwik({"fk", "--robot", "ur5"});
  EXPECT_EQ(run.exit_code, 2);
  ASSERT_EQ(lines_of(run.err).size(), 1u) << run.err;
  EXPECT_NE(run.err.find("--q"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace screwik::test
