// The CLI accepts exactly the option values the library accepts: the one table of
// tests/data/option_rules.json (docs/options.md), each value given to its flag. A valid value
// parses, and the command then fails on the unknown robot (exit 1); an invalid one is a malformed
// command line (exit 2) naming the flag. And the goal a result knows, in the text and the JSON.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "screwik/goal.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik_process.hpp"

namespace screwik::test {
namespace {

using nlohmann::json;

std::string flag_value(const json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

TEST(OptionsCommand, EveryFlagAcceptsWhatTheLibraryAccepts) {
  std::ifstream in(std::string(SCREWIK_TEST_DATA_DIR) + "/option_rules.json");
  const json table = json::parse(in);
  int checked = 0;
  for (const auto& [group, command] :
       {std::pair<std::string, std::vector<std::string>>{
            "solver", {"solve", "--robot", "no-such-robot", "--pose", "400 100 300 1 0 0 0"}},
        {"tracking", {"trajectory", "--robot", "no-such-robot"}}}) {
    for (const json& row : table[group]) {
      const std::string flag = row[1];
      for (const json& entry : row[2]) {
        std::vector<std::string> arguments = command;
        arguments.push_back(flag + "=" + flag_value(entry[0]));
        const ProcessResult run = run_screwik(arguments);
        if (entry[1].get<bool>()) {
          EXPECT_EQ(run.exit_code, 1) << flag << " " << entry[0] << ": " << run.err;
          EXPECT_NE(run.err.find("no-such-robot"), std::string::npos) << run.err;
        } else {
          EXPECT_EQ(run.exit_code, 2) << flag << " " << entry[0] << ": " << run.err;
          EXPECT_NE(run.err.find(flag), std::string::npos) << run.err;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 50);
}

// A 90° tilt of an axis goal (the seed's tool z along its tool x) reads π/2 in the text and the
// JSON, with the goal's label; lm with no iteration returns the seed.
TEST(OptionsCommand, AnAxisGoalTiltedByNinetyDegreesReadsHalfPi) {
  const Robot robot = builtin_robot("ur5");
  const Eigen::VectorXd seed = robot.nominal_configuration();
  const Eigen::Matrix4d pose = forward_kinematics(robot, seed);
  const Eigen::Vector3d direction = pose.topLeftCorner<3, 3>().col(0);
  char position[128], along[128], seed_text[256];
  std::snprintf(position, sizeof position, "%.17g %.17g %.17g", pose(0, 3), pose(1, 3), pose(2, 3));
  std::snprintf(along, sizeof along, "%.17g %.17g %.17g", direction[0], direction[1], direction[2]);
  std::string seed_values;
  for (double value : seed) {
    std::snprintf(seed_text, sizeof seed_text, "%.17g ", value);
    seed_values += seed_text;
  }
  const std::string output = (test_directory() / "axis.json").string();
  const ProcessResult run =
      run_screwik({"solve", "--robot", "ur5", "--goal", "axis", "--position", position,
                   "--direction", along, "--seed", seed_values, "--backend", "lm",
                   "--max-iterations", "0", "--max-restarts", "0", "--output", output});
  EXPECT_EQ(run.exit_code, 3) << run.err;  // the pose not reached
  EXPECT_NE(run.out.find("goal axis"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("(an angle of 1.57 rad)"), std::string::npos) << run.out;
  const json document = json::parse(read_file(output));
  const json& result = document["results"][0];
  EXPECT_EQ(result["goal"], "axis");
  EXPECT_NEAR(result["err_angle"].get<double>(), std::numbers::pi / 2, 1e-9);
  EXPECT_NEAR(result["err_rot"].get<double>(), std::numbers::sqrt2, 1e-9);
}

}  // namespace
}  // namespace screwik::test
