// `screwik solve --select … --all` and `screwik compare --select`: the fields other tools read
// ("selected_by", "solutions_seen", "solutions"), each solution checked by screwik's FK, the
// choice checked against the listed solutions. Searches are bounded by restarts (a budget too
// long for the clock is none), never by the clock.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "screwik/backends.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/model_file.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/selection.hpp"
#include "screwik/solver.hpp"
#include "screwik_process.hpp"
#include "support/random_robots.hpp"

namespace screwik::test {
namespace {

using nlohmann::json;

Eigen::VectorXd vector_from(const json& values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) {
    v[static_cast<Eigen::Index>(i)] = values[i].get<double>();
  }
  return v;
}

class SelectCommand : public ::testing::Test {
 protected:
  void SetUp() override { register_builtin_backends(); }

  // `screwik solve --targets` on `count` random reachable UR5 targets from the nominal seed, with
  // a search bounded by 100 restarts; returns the results.
  json solve(int count, const std::vector<std::string>& extra) {
    std::mt19937_64 rng(41);
    json targets = json::array();
    for (int k = 0; k < count; ++k) {
      poses_.push_back(forward_kinematics(robot_, random_configuration(robot_, rng)));
      json rows = json::array();
      for (int r = 0; r < 4; ++r) {
        rows.push_back(
            {poses_.back()(r, 0), poses_.back()(r, 1), poses_.back()(r, 2), poses_.back()(r, 3)});
      }
      targets.push_back({{"pose", rows}});
    }
    const std::filesystem::path file = test_directory() / "targets.json";
    write_file(file, json{{"targets", targets}}.dump());
    std::vector<std::string> arguments = {"solve",     "--robot",        "ur5",
                                          "--targets", file.string(),    "--time-budget-ms",
                                          "1e300",     "--max-restarts", "100"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    const ProcessResult run = run_screwik(arguments);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return json::parse(run.out).at("results");
  }

  double pose_gap(const Eigen::VectorXd& q, int target) const {
    const PoseError error =
        pose_error(forward_kinematics(robot_, q), poses_[static_cast<std::size_t>(target)]);
    return std::max(error.rotation, error.position / robot_.length_scale());
  }

  const Robot robot_ = builtin_robot("ur5");
  std::vector<Eigen::Matrix4d> poses_;
};

TEST_F(SelectCommand, AllListsDistinctConvergedSolutionsAndClosestIsTheNearestOfThem) {
  const json results = solve(6, {"--select", "closest", "--all"});
  const Eigen::VectorXd seed = robot_.nominal_configuration();
  for (std::size_t k = 0; k < results.size(); ++k) {
    const json& r = results[k];
    ASSERT_EQ(r.at("status"), "converged");
    EXPECT_EQ(r.at("selected_by"), "closest");
    const json& solutions = r.at("solutions");
    EXPECT_EQ(r.at("solutions_seen").get<std::size_t>(), solutions.size());
    EXPECT_GE(solutions.size(), 2u);
    EXPECT_LE(solutions.size(), 16u);  // a 6R arm has at most 16
    const Eigen::VectorXd chosen = vector_from(r.at("q"));
    double nearest = std::numeric_limits<double>::infinity();
    std::vector<Eigen::VectorXd> listed;
    for (const json& solution : solutions) {
      const Eigen::VectorXd q = vector_from(solution.at("q"));
      EXPECT_LT(pose_gap(q, static_cast<int>(k)), 1e-9);
      const PoseError error = pose_error(forward_kinematics(robot_, q), poses_[k]);
      EXPECT_NEAR(solution.at("err_rot").get<double>(), error.rotation, 1e-12);
      EXPECT_NEAR(solution.at("err_pos").get<double>(), error.position,
                  1e-12 * robot_.length_scale());
      for (const Eigen::VectorXd& other : listed) {
        EXPECT_GE(solution_distance(robot_, q, other), kSameSolutionDistance) << "duplicate";
      }
      listed.push_back(q);
      nearest = std::min(nearest, solution_distance(robot_, q, seed));
    }
    EXPECT_NEAR(solution_distance(robot_, chosen, seed), nearest, 1e-9) << "target " << k;
  }
}

TEST_F(SelectCommand, ManipulabilityPicksTheMostManipulableOfTheListedSolutions) {
  const json results = solve(4, {"--select", "manipulability", "--all"});
  Workspace ws(robot_);
  for (const json& r : results) {
    ASSERT_EQ(r.at("status"), "converged");
    EXPECT_EQ(r.at("selected_by"), "manipulability");
    const double chosen = jacobian_measures(robot_, vector_from(r.at("q")), ws).manipulability;
    for (const json& solution : r.at("solutions")) {
      EXPECT_LE(jacobian_measures(robot_, vector_from(solution.at("q")), ws).manipulability,
                chosen * (1 + 1e-9));
    }
  }
}

TEST_F(SelectCommand, WithoutAllThereIsNoListAndFirstSeesOneSolution) {
  for (const json& r : solve(3, {})) {
    EXPECT_FALSE(r.contains("solutions"));
    EXPECT_EQ(r.at("selected_by"), "first");
    EXPECT_EQ(r.at("solutions_seen"), r.at("status") == "converged" ? 1 : 0);
  }
}

TEST_F(SelectCommand, PoseFormListsEverySolutionAndAnUnknownCriterionIsAMalformedCommandLine) {
  const ProcessResult run =
      run_screwik({"solve", "--robot", "ur5", "--pose", "400 200 300 0 1 0 0", "--select",
                   "condition", "--all", "--time-budget-ms", "1e300"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("selected by condition among"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("distinct solutions:"), std::string::npos) << run.out;
  const ProcessResult bad =
      run_screwik({"solve", "--robot", "ur5", "--pose", "400 200 300 0 1 0 0", "--select", "best"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--select"), std::string::npos) << bad.err;
}

TEST_F(SelectCommand, CompareReportsTheCriterion) {
  const ProcessResult run =
      run_screwik({"compare", "--robot", "ur5", "--targets", "3", "--backends", "lm", "--select",
                   "closest", "--max-restarts", "5", "--format", "json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(json::parse(run.out).at("select"), "closest");
  const ProcessResult table = run_screwik(
      {"compare", "--robot", "ur5", "--targets", "3", "--backends", "lm", "--select", "condition"});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("selected by condition"), std::string::npos) << table.out;
}

}  // namespace
}  // namespace screwik::test
