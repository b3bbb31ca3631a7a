// Bad input, case by case: every malformed file, number, shape and path the `screwik` command
// can meet gets its documented exit code and one line on stderr that names what is wrong (the
// file, the target, the joint or the field) — never a crash, a hang or a silent wrong answer.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "screwik_process.hpp"

namespace screwik::test {
namespace {

// A model file with `joints` and `home` spliced in, the rest a valid 2-joint arm in mm.
std::string model(const std::string& joints, const std::string& home) {
  return R"({"name": "arm", "length_unit": "mm", "joints": )" + joints + R"(, "home": )" + home +
         "}";
}
const std::string kJoints =
    R"([{"name": "j1", "type": "revolute", "omega": [0,0,1], "v": [0,0,0], "limits": [-3, 3]},
        {"name": "j2", "type": "prismatic", "v": [0,0,1], "limits": [-200, 200]}])";
const std::string kHome = "[[1,0,0,100],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";

// A targets file holding `target` (one JSON object) for the 6-joint UR5.
std::string targets(const std::string& target) { return R"({"targets": [)" + target + "]}"; }
const std::string kPose = "[[1,0,0,300],[0,1,0,100],[0,0,1,400],[0,0,0,1]]";

// A URDF with the given joints between links a, b and c.
std::string urdf(const std::string& body) {
  return R"(<?xml version="1.0"?><robot name="r"><link name="a"/><link name="b"/><link name="c"/>)" +
         body + "</robot>";
}
const std::string kUrdfJoints =
    R"(<joint name="ab" type="revolute"><parent link="a"/><child link="b"/>
       <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
       <joint name="bc" type="revolute"><parent link="b"/><child link="c"/>
       <origin xyz="0.5 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)";

struct BadInput {
  std::string name;
  // Files written into the test's directory first: file name and contents.
  std::vector<std::pair<std::string, std::string>> files;
  // The command line; "@" at the start of a word is replaced by the test directory.
  std::vector<std::string> arguments;
  int exit_code;
  // Each must appear on the single line of stderr.
  std::vector<std::string> message;
};

void PrintTo(const BadInput& c, std::ostream* out) { *out << c.name; }

std::string repeated(const std::string& text, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += text;
  return out;
}

const std::string kBinary("\x00\xff\xfe\x01{\x80\"targets\x00", 14);

std::vector<BadInput> cases() {
  const std::vector<std::string> solve = {"solve", "--robot", "ur5", "--pose",
                                          "400 200 300 0 1 0 0"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> out = solve;
    out.insert(out.end(), extra.begin(), extra.end());
    return out;
  };
  auto solve_targets = [](const std::string& file) {
    return std::vector<std::string>{"solve", "--robot", "ur5", "--targets", "@/" + file};
  };
  auto fk_model = [](const std::string& file) {
    return std::vector<std::string>{"fk", "--robot", "@/" + file, "--q", "0 0"};
  };
  return {
      // --- Model files. ---
      {"model_empty", {{"m.json", ""}}, fk_model("m.json"), 1, {"m.json"}},
      {"model_truncated",
       {{"m.json", R"({"name": "arm", "joints": [)"}},
       fk_model("m.json"),
       1,
       {"m.json", "JSON"}},
      {"model_binary", {{"m.json", kBinary}}, fk_model("m.json"), 1, {"m.json"}},
      {"model_no_joints",
       {{"m.json", model("[]", kHome)}},
       fk_model("m.json"),
       1,
       {"m.json", "joints"}},
      {"model_duplicate_key",
       {{"m.json",
         R"({"name": "arm", "joints": )" + kJoints + R"(, "joints": [], "home": )" + kHome + "}"}},
       fk_model("m.json"),
       1,
       {"m.json", "joints"}},
      {"model_unknown_key",
       {{"m.json", R"({"name": "arm", "colour": "red", "joints": )" + kJoints + R"(, "home": )" +
                       kHome + "}"}},
       fk_model("m.json"),
       1,
       {"m.json", "colour"}},
      {"model_non_unit_axis",
       {{"m.json",
         model(R"([{"name": "j1", "type": "revolute", "omega": [0,0,2], "v": [0,0,0]}])", kHome)}},
       {"fk", "--robot", "@/m.json", "--q", "0"},
       1,
       {"m.json", "j1", "omega"}},
      {"model_number_too_large",
       {{"m.json", model(kJoints, "[[1,0,0,1e400],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")}},
       fk_model("m.json"),
       1,
       {"m.json"}},
      {"model_huge_length",
       {{"m.json", model(kJoints, "[[1,0,0,1e308],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")}},
       fk_model("m.json"),
       1,
       {"m.json", "home"}},
      {"model_reversed_limits",
       {{"m.json",
         model(
             R"([{"name": "j1", "type": "revolute", "omega": [0,0,1], "v": [0,0,0], "limits": [1, -1]}])",
             kHome)}},
       {"fk", "--robot", "@/m.json", "--q", "0"},
       1,
       {"m.json", "j1", "limits"}},
      {"model_unknown_joint_type",
       {{"m.json",
         model(R"([{"name": "j1", "type": "spherical", "omega": [0,0,1], "v": [0,0,0]}])", kHome)}},
       {"fk", "--robot", "@/m.json", "--q", "0"},
       1,
       {"m.json", "j1", "spherical"}},
      {"model_home_reflection",
       {{"m.json", model(kJoints, "[[-1,0,0,100],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")}},
       fk_model("m.json"),
       1,
       {"m.json", "home"}},
      {"model_home_wrong_shape",
       {{"m.json", model(kJoints, "[[1,0,0,100],[0,1,0,0],[0,0,1,0]]")}},
       fk_model("m.json"),
       1,
       {"m.json", "home"}},
      {"model_limit_not_a_number",
       {{"m.json",
         model(
             R"([{"name": "j1", "type": "revolute", "omega": [0,0,1], "v": [0,0,0], "limits": ["a", 1]}])",
             kHome)}},
       {"fk", "--robot", "@/m.json", "--q", "0"},
       1,
       {"m.json", "j1"}},
      {"model_duplicate_joint_name",
       {{"m.json", model(R"([{"name": "j1", "type": "revolute", "omega": [0,0,1], "v": [0,0,0]},
                  {"name": "j1", "type": "prismatic", "v": [0,0,1]}])",
                         kHome)}},
       fk_model("m.json"),
       1,
       {"m.json", "joint 2 ('j1')", "unique"}},
      {"model_nested_too_deep",
       {{"m.json", model(std::string(300, '[') + std::string(300, ']'), kHome)}},
       fk_model("m.json"),
       1,
       {"m.json", "nested deeper than 256"}},
      {"model_directory", {}, {"fk", "--robot", "@", "--q", "0"}, 1, {"cannot"}},
      {"model_missing", {}, fk_model("absent.json"), 1, {"absent.json"}},
      {"robot_unknown_name", {}, {"fk", "--robot", "nosuch", "--q", "0"}, 1, {"nosuch"}},

      // --- URDF files. ---
      {"urdf_truncated",
       {{"r.urdf", urdf(kUrdfJoints).substr(0, 120)}},
       {"fk", "--robot", "@/r.urdf", "--q", "0 0"},
       1,
       {"r.urdf"}},
      {"urdf_empty", {{"r.urdf", ""}}, {"fk", "--robot", "@/r.urdf", "--q", "0 0"}, 1, {"r.urdf"}},
      {"urdf_unknown_tip",
       {{"r.urdf", urdf(kUrdfJoints)}},
       {"fk", "--robot", "@/r.urdf", "--tip", "nosuch", "--q", "0 0"},
       1,
       {"nosuch"}},
      {"urdf_zero_axis",
       {{"r.urdf", urdf(R"(<joint name="ab" type="revolute"><parent link="a"/><child link="b"/>
                 <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
                 <joint name="bc" type="revolute"><parent link="b"/><child link="c"/>
                 <axis xyz="0 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)")}},
       {"fk", "--robot", "@/r.urdf", "--q", "0 0"},
       1,
       {"r.urdf", "bc"}},
      // 350 KB of nesting: tinyxml's recursive parse overflowed the stack.
      {"urdf_nested_too_deep",
       {{"r.urdf",
         "<robot name=\"d\">" + repeated("<a>", 50000) + repeated("</a>", 50000) + "</robot>"}},
       {"fk", "--robot", "@/r.urdf", "--q", "0"},
       1,
       {"r.urdf", "line 1", "nested deeper than 128"}},
      {"urdf_binary",
       {{"r.urdf", kBinary}},
       {"fk", "--robot", "@/r.urdf", "--q", "0"},
       1,
       {"r.urdf"}},

      // --- Targets files. ---
      {"targets_empty", {{"t.json", ""}}, solve_targets("t.json"), 1, {"t.json"}},
      {"targets_truncated",
       {{"t.json", R"({"targets": [{"pose": [[1,0)"}},
       solve_targets("t.json"),
       1,
       {"t.json", "JSON"}},
      {"targets_binary", {{"t.json", kBinary}}, solve_targets("t.json"), 1, {"t.json"}},
      {"targets_number_too_large",
       {{"t.json", R"({"targets":[{"pose":[[1e400]]}]})"}},
       solve_targets("t.json"),
       1,
       {"t.json"}},
      {"targets_duplicate_key",
       {{"t.json", targets(R"({"pose": )" + kPose + R"(, "pose": )" + kPose + "}")}},
       solve_targets("t.json"),
       1,
       {"t.json", "pose"}},
      {"targets_unknown_key",
       {{"t.json", targets(R"({"pose": )" + kPose + R"(, "guess": 1})")}},
       solve_targets("t.json"),
       1,
       {"t.json", "target 1", "guess"}},
      {"targets_seed_length",
       {{"t.json", targets(R"({"pose": )" + kPose + R"(, "seed": [0, 0]})")}},
       solve_targets("t.json"),
       1,
       {"t.json", "target 1", "seed"}},
      {"targets_seed_too_large",
       {{"t.json", targets(R"({"pose": )" + kPose + R"(, "seed": [0,0,0,0,0,1e400]})")}},
       solve_targets("t.json"),
       1,
       {"t.json"}},
      {"targets_rotation_off_so3",
       {{"t.json", targets(R"({"pose": [[2,0,0,300],[0,1,0,100],[0,0,1,400],[0,0,0,1]]})")}},
       solve_targets("t.json"),
       1,
       {"t.json", "target 1", "SO(3)"}},
      {"targets_not_an_array",
       {{"t.json", R"({"targets": {"pose": 1}})"}},
       solve_targets("t.json"),
       1,
       {"t.json", "targets"}},
      // 120 KB of nesting: dumping it into the error message overflowed the stack.
      {"targets_nested_too_deep",
       {{"t.json", R"({"targets":[{"position":[1,2,3],"goal":)" + std::string(60000, '[') +
                       std::string(60000, ']') + "}]}"}},
       solve_targets("t.json"),
       1,
       {"t.json", "target 1", "nested deeper than 256"}},
      // Read up to the limit, then refused (it was read until the memory ran out).
      {"targets_dev_zero",
       {},
       {"solve", "--robot", "ur5", "--targets", "/dev/zero"},
       1,
       {"/dev/zero", "more than the limit of 67108864 bytes", "--max-input-mb"}},
      {"targets_over_max_input_mb",
       {{"t.json", targets(R"({"pose": )" + kPose + "}")}},
       {"solve", "--robot", "ur5", "--targets", "@/t.json", "--max-input-mb", "0.00001"},
       1,
       {"t.json", "bytes, more than the limit of 11 bytes"}},
      {"max_input_mb_nan", {}, with({"--max-input-mb", "nan"}), 2, {"--max-input-mb"}},
      {"targets_directory", {}, {"solve", "--robot", "ur5", "--targets", "@"}, 1, {"cannot"}},
      {"targets_missing", {}, solve_targets("absent.json"), 1, {"absent.json"}},

      // --- Numbers and values on the command line. ---
      {"budget_nan", {}, with({"--time-budget-ms", "nan"}), 2, {"--time-budget-ms"}},
      {"budget_negative", {}, with({"--time-budget-ms", "-1"}), 2, {"--time-budget-ms"}},
      {"tol_rot_nan", {}, with({"--tol-rot", "nan"}), 2, {"--tol-rot"}},
      {"tol_rot_negative", {}, with({"--tol-rot", "-1"}), 2, {"--tol-rot"}},
      {"tol_pos_infinite", {}, with({"--tol-pos", "inf"}), 2, {"--tol-pos"}},
      {"tol_angle_nan", {}, with({"--tol-angle", "nan"}), 2, {"--tol-angle"}},
      {"tol_angle_infinite", {}, with({"--tol-angle", "inf"}), 2, {"--tol-angle"}},
      {"tol_angle_with_tol_rot",
       {},
       with({"--tol-angle", "1e-5", "--tol-rot", "1e-5"}),
       2,
       {"--tol-angle"}},
      {"lambda_nan", {}, with({"--lambda", "nan"}), 2, {"--lambda"}},
      {"lambda_zero", {}, with({"--lambda", "0"}), 2, {"--lambda"}},
      {"random_seed_negative", {}, with({"--random-seed", "-1"}), 2, {"--random-seed"}},
      {"restarts_negative", {}, with({"--max-restarts", "-1"}), 2, {"--max-restarts"}},
      {"setting_out_of_range",
       {},
       with({"--backend", "niccd", "--set", "stall_iterations=99999999999"}),
       1,
       {"stall_iterations", "99999999999"}},
      {"setting_nan", {}, with({"--backend", "niccd", "--set", "epsilon_2=nan"}), 1, {"epsilon_2"}},
      {"setting_unknown", {}, with({"--backend", "niccd", "--set", "speed=11"}), 1, {"speed"}},
      {"backend_unknown", {}, with({"--backend", "nosuch"}), 1, {"nosuch"}},
      {"backend_chain_empty_link", {}, with({"--backend", "lm+"}), 1, {"lm+"}},
      {"pose_six_values",
       {},
       {"solve", "--robot", "ur5", "--pose", "400 200 300 0 1 0"},
       1,
       {"--pose", "7 values"}},
      {"pose_nan", {}, {"solve", "--robot", "ur5", "--pose", "400 nan 300 0 1 0 0"}, 1, {"--pose"}},
      {"pose_too_large",
       {},
       {"solve", "--robot", "ur5", "--pose", "1e400 200 300 0 1 0 0"},
       1,
       {"--pose"}},
      {"pose_zero_quaternion",
       {},
       {"solve", "--robot", "ur5", "--pose", "400 200 300 0 0 0 0"},
       1,
       {"--pose", "quaternion"}},
      {"pose_quaternion_far_from_unit",
       {},
       {"solve", "--robot", "ur5", "--pose", "400 200 300 0 1.01 0 0"},
       1,
       {"--pose", "norm", "--orthonormalize"}},
      {"seed_length", {}, with({"--seed", "0 0 0"}), 1, {"--seed", "6"}},
      {"seed_infinite", {}, with({"--seed", "0 0 0 0 0 inf"}), 1, {"--seed"}},
      {"fk_q_length", {}, {"fk", "--robot", "ur5", "--q", "0 0"}, 1, {"--q", "6"}},
      {"fk_q_nan", {}, {"fk", "--robot", "ur5", "--q", "0 0 0 0 0 nan"}, 1, {"--q"}},
      {"compare_no_targets", {}, {"compare", "--robot", "ur5", "--targets", "0"}, 1, {"--targets"}},
      {"compare_negative_targets",
       {},
       {"compare", "--robot", "ur5", "--targets", "-5"},
       1,
       {"--targets", "count", "'-5'"}},
      {"compare_no_backends",
       {},
       {"compare", "--robot", "ur5", "--targets", "1", "--backends", ""},
       1,
       {"--backends", "no backend"}},

      // --- Goals a backend cannot take: the reason, not a NaN answer "not reached". ---
      {"goal_bounded_for_ccd",
       {},
       with({"--backend", "ccd", "--bounds", "1 1 1 0.1 0.1 0.1"}),
       1,
       {"ccd", "'bounded' goal"}},

      // --- Trajectories. ---
      {"trajectory_too_many_poses",
       {},
       {"trajectory", "--robot", "ur5", "--rate-hz", "1e9", "--duration-s", "1e9", "--out", "@"},
       1,
       {"--rate-hz", "--duration-s", "1e+18 poses", "200001"}},
  };
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, GetsItsExitCodeAndOneLineNamingTheProblem) {
  const BadInput& c = GetParam();
  const std::filesystem::path dir = test_directory();
  for (const auto& [name, contents] : c.files) write_file(dir / name, contents);
  std::vector<std::string> arguments = c.arguments;
  for (std::string& word : arguments) {
    if (!word.empty() && word[0] == '@') word = dir.string() + word.substr(1);
  }
  const ProcessResult run = run_screwik(arguments);
  EXPECT_EQ(run.exit_code, c.exit_code) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  ASSERT_EQ(lines_of(run.err).size(), 1u) << run.err;
  for (const std::string& part : c.message) {
    EXPECT_NE(run.err.find(part), std::string::npos) << "expected '" << part << "' in: " << run.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTest, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadInput>& info) {
                           return info.param.name;
                         });

TEST(BadInput, TheSuiteCoversAtLeastFortyCases) { EXPECT_GE(cases().size(), 40u); }

}  // namespace
}  // namespace screwik::test
