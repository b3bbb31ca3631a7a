// Goals on the command line: `solve --goal` with --position, --axis, --direction (and --pose for
// an orientation), targets files of every goal with "goal" in each result, `compare --goal`, and
// the errors of flags that do not go with a goal. Every converged answer is checked by screwik's
// FK against the goal's own test.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "screwik/backends.hpp"
#include "screwik/lie_group.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/registry.hpp"
#include "screwik/verification.hpp"
#include "screwik_process.hpp"
#include "support/random_robots.hpp"

namespace screwik::test {
namespace {

using nlohmann::json;

Eigen::VectorXd q_of(const json& result) {
  const std::vector<double> q = result.at("q").get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
}

// The --q "…" line of a readable answer.
Eigen::VectorXd q_of_readable(const std::string& out) {
  const std::size_t at = out.find("--q \"");
  EXPECT_NE(at, std::string::npos) << out;
  std::istringstream values(out.substr(at + 5, out.find('"', at + 5) - at - 5));
  std::vector<double> q;
  for (double v; values >> v;) q.push_back(v);
  return Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
}

json vector_json(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

class GoalCommand : public ::testing::Test {
 protected:
  void SetUp() override { register_builtin_backends(); }

  // FK of q meets `goal` at the default tolerances (1e-9, 1e-9·L).
  void expect_meets(const Goal& goal, const Eigen::VectorXd& q) const {
    const Verification v = verify(robot_, goal, q, {1e-9, 1e-9 * robot_.length_scale()});
    EXPECT_TRUE(v.reached()) << to_string(goal.kind()) << ": Err_R " << v.error.rotation
                             << ", Err_P " << v.error.position;
  }

  const Robot robot_ = builtin_robot("ur5");
};

TEST_F(GoalCommand, OneOffSolvesMeetTheirGoal) {
  const Eigen::Matrix4d T =
      forward_kinematics(robot_, (Eigen::VectorXd(6) << 0.3, -1.0, 1.2, 0.4, -0.9, 0.7).finished());
  const Eigen::Vector3d p = T.topRightCorner<3, 1>();
  const Eigen::Vector3d d = T.topLeftCorner<3, 3>().col(2);
  const std::string position =
      std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]);
  const Goal position_goal = Goal::position(p);
  {
    const ProcessResult run = run_screwik({"solve", "--robot", "ur5", "--position", position});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("goal position: converged"), std::string::npos) << run.out;
    expect_meets(position_goal, q_of_readable(run.out));
  }
  {
    char direction[128];
    std::snprintf(direction, sizeof direction, "%.17g %.17g %.17g", d[0], d[1], d[2]);
    const ProcessResult run =
        run_screwik({"solve", "--robot", "ur5", "--goal", "axis", "--position", position, "--axis",
                     "0 0 1", "--direction", direction});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("goal axis: converged"), std::string::npos) << run.out;
    expect_meets(Goal::axis(p, Eigen::Vector3d::UnitZ(), d.normalized()), q_of_readable(run.out));
  }
  {
    // The quaternion (w, x, y, z) = (0, 1, 0, 0): a half-turn about x; the position is ignored.
    const ProcessResult run = run_screwik(
        {"solve", "--robot", "ur5", "--goal", "orientation", "--pose", "1e6 0 0 0 1 0 0"});
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("goal orientation: converged"), std::string::npos) << run.out;
    expect_meets(Goal::orientation(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()),
                 q_of_readable(run.out));
  }
}

// --bounds and --weights with --pose: the goal each flag makes, met by FK of the answer.
TEST_F(GoalCommand, OneOffBoundedAndWeightedSolvesMeetTheirGoal) {
  const Eigen::Matrix4d T =
      forward_kinematics(robot_, (Eigen::VectorXd(6) << 0.3, -1.0, 1.2, 0.4, -0.9, 0.7).finished());
  // The pose turned by 1 rad about the tool's z: reachable only with that rotation free.
  Eigen::Matrix4d turned = T;
  turned.topLeftCorner<3, 3>() = T.topLeftCorner<3, 3>() * exp_so3(Eigen::Vector3d(0, 0, 1.0));
  const Eigen::Quaterniond quaternion(Eigen::Matrix3d(turned.topLeftCorner<3, 3>()));
  char pose[256];
  std::snprintf(pose, sizeof pose, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g", turned(0, 3),
                turned(1, 3), turned(2, 3), quaternion.w(), quaternion.x(), quaternion.y(),
                quaternion.z());
  const Vector6d free_yaw_bounds =
      (Vector6d() << 0, 0, 0, 0, 0, std::numeric_limits<double>::infinity()).finished();
  const Vector6d free_yaw_weights = (Vector6d() << 1, 1, 1, 1, 1, 0).finished();
  for (const auto& [flags, goal] : std::vector<std::pair<std::vector<std::string>, Goal>>{
           {{"--bounds", "0 0 0 0 0 inf"}, Goal::bounded(turned, free_yaw_bounds)},
           {{"--goal", "weighted", "--weights", "1,1,1,1,1,0"},
            Goal::weighted(turned, free_yaw_weights)}}) {
    const std::filesystem::path output = test_directory() / "log_goal.json";
    std::vector<std::string> arguments = {"solve", "--robot",  "ur5",          "--pose",
                                          pose,    "--output", output.string()};
    arguments.insert(arguments.end(), flags.begin(), flags.end());
    const ProcessResult run = run_screwik(arguments);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json result = json::parse(read_file(output)).at("results").at(0);
    EXPECT_EQ(result.at("goal"), to_string(goal.kind()));
    ASSERT_EQ(result.at("status"), "converged") << run.out;
    expect_meets(goal, q_of(result));
  }
  // The same pose as a full pose goal: reached too (the arm has the turn), but not the pose
  // turned by 1 rad about the base's x with only tool yaw free.
  Eigen::Matrix4d tilted = T;
  tilted.topLeftCorner<3, 3>() = exp_so3(Eigen::Vector3d(1.0, 0, 0)) * T.topLeftCorner<3, 3>();
  tilted.topRightCorner<3, 1>() = Eigen::Vector3d(5000, 0, 0);
  const Eigen::Quaterniond q_tilted(Eigen::Matrix3d(tilted.topLeftCorner<3, 3>()));
  std::snprintf(pose, sizeof pose, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g", tilted(0, 3),
                tilted(1, 3), tilted(2, 3), q_tilted.w(), q_tilted.x(), q_tilted.y(), q_tilted.z());
  const ProcessResult unreachable =
      run_screwik({"solve", "--robot", "ur5", "--pose", pose, "--bounds", "1 1 1 0 0 inf",
                   "--max-restarts", "2"});
  EXPECT_EQ(unreachable.exit_code, 3) << unreachable.out;
}

TEST_F(GoalCommand, TargetsFileOfEveryGoalGivesEachResultItsGoal) {
  std::mt19937_64 rng(3);
  std::vector<Goal> goals;
  json targets = json::array();
  for (const GoalKind kind :
       {GoalKind::kPose, GoalKind::kPosition, GoalKind::kOrientation, GoalKind::kAxis}) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Matrix4d T = forward_kinematics(robot_, random_configuration(robot_, rng));
      goals.push_back(Goal::met_by(kind, T, random_unit_vector(rng)));
      const Goal& goal = goals.back();
      json target = {{"goal", to_string(kind)}};
      if (kind == GoalKind::kPose) {
        json rows = json::array();
        for (int r = 0; r < 4; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
        target["pose"] = rows;
      } else if (kind == GoalKind::kOrientation) {
        json rows = json::array();
        for (int r = 0; r < 3; ++r) rows.push_back({T(r, 0), T(r, 1), T(r, 2)});
        target["rotation"] = rows;
      } else {
        target["position"] = vector_json(goal.position());
      }
      if (kind == GoalKind::kAxis) {
        target["axis"] = vector_json(goal.tool_axis());
        target["direction"] = vector_json(goal.base_direction());
      }
      targets.push_back(target);
    }
  }
  const std::filesystem::path file = test_directory() / "goals.json";
  write_file(file, json{{"targets", targets}}.dump());
  const ProcessResult run = run_screwik({"solve", "--robot", "ur5", "--targets", file.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json results = json::parse(run.out).at("results");
  ASSERT_EQ(results.size(), goals.size());
  for (std::size_t k = 0; k < goals.size(); ++k) {
    EXPECT_EQ(results[k].at("goal"), to_string(goals[k].kind())) << k;
    ASSERT_EQ(results[k].at("status"), "converged") << k;
    expect_meets(goals[k], q_of(results[k]));
    // err_rot and err_pos are the goal's own measures.
    const PoseError error = goals[k].error(forward_kinematics(robot_, q_of(results[k])));
    EXPECT_NEAR(results[k].at("err_rot").get<double>(), error.rotation, 1e-12) << k;
    EXPECT_NEAR(results[k].at("err_pos").get<double>(), error.position, 1e-9) << k;
  }
}

TEST_F(GoalCommand, FlagsThatDoNotGoWithTheGoalAreErrorsNamingThem) {
  struct Case {
    std::vector<std::string> arguments;
    std::string mention;
  };
  const std::vector<Case> cases = {
      {{"--goal", "axis", "--position", "1 2 3"}, "--direction"},
      {{"--position", "1 2 3", "--direction", "0 0 2"}, "--direction"},
      {{"--position", "1 2 3", "--axis", "1 1 0", "--direction", "0 0 1"}, "unit vector"},
      {{"--goal", "position", "--pose", "1 2 3 1 0 0 0"}, "--position"},
      {{"--goal", "pose", "--position", "1 2 3"}, "--pose"},
      {{"--position", "1 2"}, "--position"},
      {{"--goal", "sideways", "--position", "1 2 3"}, "--goal"},
      {{"--pose", "1 2 3 1 0 0 0", "--direction", "0 0 1"}, "--direction"},
      {{"--pose", "1 2 3 1 0 0 0", "--bounds", "1 1 1 0 0"}, "6 numbers"},
      {{"--pose", "1 2 3 1 0 0 0", "--bounds", "1 1 -1 0 0 0"}, "--bounds: value 3"},
      {{"--pose", "1 2 3 1 0 0 0", "--bounds", "1 1 1 0 0 nan"}, "--bounds: value 6"},
      {{"--pose", "1 2 3 1 0 0 0", "--weights", "1 1 1 1 1 inf"}, "--weights: value 6"},
      {{"--pose", "1 2 3 1 0 0 0", "--bounds", "1 1 1 0 0 0", "--weights", "1 1 1 1 1 1"},
       "--bounds and --weights"},
      {{"--pose", "1 2 3 1 0 0 0", "--goal", "bounded"}, "--bounds"},
      {{"--pose", "1 2 3 1 0 0 0", "--goal", "pose", "--weights", "1 1 1 1 1 0"}, "--weights"},
      {{"--pose", "1 2 3 1 0 0 0", "--bounds-frame", "base"}, "--bounds-frame goes with"},
      {{"--pose", "1 2 3 1 0 0 0", "--bounds", "1 1 1 0 0 0", "--bounds-frame", "world"},
       "--bounds-frame"},
      {{"--position", "1 2 3", "--bounds", "1 1 1 0 0 0"}, "--bounds"},
      {{"--pose", "1 2 3 1 0 0 0", "--weights", "0 0 0 0 0 0"}, "all 0"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> arguments = {"solve", "--robot", "ur5"};
    arguments.insert(arguments.end(), c.arguments.begin(), c.arguments.end());
    const ProcessResult run = run_screwik(arguments);
    EXPECT_NE(run.exit_code, 0) << c.mention;
    EXPECT_NE(run.err.find(c.mention), std::string::npos) << run.err;
  }
  // A targets file states its goals: --goal does not go with it.
  const std::filesystem::path file = test_directory() / "one.json";
  write_file(file, R"({"targets": [{"position": [1, 2, 3]}]})");
  const ProcessResult run =
      run_screwik({"solve", "--robot", "ur5", "--targets", file.string(), "--goal", "position"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("--goal"), std::string::npos) << run.err;
}

// The success counts are of restarts bounded by count, not by compare's 5 ms budget, which a slow
// (sanitized) build or a loaded machine would make bind.
TEST_F(GoalCommand, CompareTakesTheGoalOfRandomTargetsAndItsPeer) {
  if (!BackendRegistry::global().contains("kdl-lma")) GTEST_SKIP() << "kdl-lma not registered";
  const ProcessResult run = run_screwik({"compare", "--robot", "ur5", "--targets", "20", "--goal",
                                         "position", "--backends", "lm,kdl-lma", "--time-budget-ms",
                                         "1e300", "--max-restarts", "100", "--format", "json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json doc = json::parse(run.out);
  EXPECT_EQ(doc.at("goal"), "position");
  EXPECT_EQ(doc.at("peer"), "kdl-lma");
  for (const json& backend : doc.at("backends")) {
    EXPECT_EQ(backend.at("successes"), 20) << backend.at("name");
  }
  // A free yaw about the tool's z, bounded and weighted (LMA takes weights, in the goal's frame).
  for (const auto& flags : std::vector<std::vector<std::string>>{
           {"--goal", "bounded", "--bounds", "0 0 0 0 0 inf", "--backends", "lm,nr"},
           {"--goal", "weighted", "--weights", "1 1 1 1 1 0", "--backends", "lm,kdl-lma"}}) {
    std::vector<std::string> arguments = {"compare", "--robot",        "ur5",  "--targets",
                                          "20",      "--format",       "json", "--time-budget-ms",
                                          "1e300",   "--max-restarts", "100"};
    arguments.insert(arguments.end(), flags.begin(), flags.end());
    const ProcessResult log_goal = run_screwik(arguments);
    ASSERT_EQ(log_goal.exit_code, 0) << log_goal.err;
    const json report = json::parse(log_goal.out);
    EXPECT_EQ(report.at("goal"), flags[1]);
    for (const json& backend : report.at("backends")) {
      EXPECT_GE(backend.at("successes").get<int>(), 19) << backend.at("name") << " " << flags[1];
    }
  }
  const ProcessResult no_bounds = run_screwik(
      {"compare", "--robot", "ur5", "--targets", "5", "--goal", "bounded", "--backends", "lm"});
  EXPECT_EQ(no_bounds.exit_code, 1);
  EXPECT_NE(no_bounds.err.find("--bounds"), std::string::npos) << no_bounds.err;
  // NR_JL solves only poses: every target fails as invalid_input, never as a success.
  const ProcessResult nr_jl = run_screwik({"compare", "--robot", "ur5", "--targets", "5", "--goal",
                                           "axis", "--backends", "kdl-nr-jl", "--format", "json"});
  ASSERT_EQ(nr_jl.exit_code, 0) << nr_jl.err;
  const json refused = json::parse(nr_jl.out).at("backends").at(0);
  EXPECT_EQ(refused.at("successes"), 0);
  EXPECT_EQ(refused.at("failures").at("invalid_input"), 5);
}

}  // namespace
}  // namespace screwik::test
