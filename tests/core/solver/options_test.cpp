// The options' one validator per type (problem()), the one deadline of a solve (posture phase,
// trajectory points and paths, counted in backend runs, never timed), the one owner of λ, and the
// goal a result knows.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "screwik/goal.hpp"
#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/solver.hpp"
#include "screwik/trajectory.hpp"
#include "support/counting_backend.hpp"

namespace screwik {
namespace {

using test::CountingBackend;

double table_value(const nlohmann::json& value) {
  if (value.is_number()) return value.get<double>();
  const std::string text = value.get<std::string>();
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  return text == "inf" ? std::numeric_limits<double>::infinity()
                       : -std::numeric_limits<double>::infinity();
}

nlohmann::json option_table() {
  std::ifstream in(std::string(SCREWIK_TEST_DATA_DIR) + "/option_rules.json");
  return nlohmann::json::parse(in);
}

// Every value of the table is valid in C++ exactly when the table says, and a problem names the
// option. (tests/apps/options_command_test.cpp and python/tests/test_options.py check the same
// table through the CLI and Python.)
TEST(OptionRules, TheTableHoldsForTheLibrary) {
  const std::map<std::string, std::function<void(SolverOptions&, double)>> solver = {
      {"tol_rot", [](SolverOptions& o, double v) { o.tol_rot = v; }},
      {"tol_pos", [](SolverOptions& o, double v) { o.tol_pos = v; }},
      {"max_iterations", [](SolverOptions& o, double v) { o.max_iterations = int(v); }},
      {"time_budget_ms", [](SolverOptions& o, double v) { o.time_budget_ms = v; }},
      {"max_restarts", [](SolverOptions& o, double v) { o.max_restarts = int(v); }},
      {"lambda", [](SolverOptions& o, double v) { o.lambda = v; }},
      {"max_posture_steps", [](SolverOptions& o, double v) { o.posture.max_steps = int(v); }}};
  const std::map<std::string, std::function<void(TrackingOptions&, double)>> tracking = {
      {"jump_rad", [](TrackingOptions& o, double v) { o.jump_rad = v; }},
      {"near_restarts", [](TrackingOptions& o, double v) { o.near_restarts = int(v); }},
      {"near_radius_rad", [](TrackingOptions& o, double v) { o.near_radius_rad = v; }},
      {"point_budget_ms", [](TrackingOptions& o, double v) { o.point_budget_ms = v; }},
      {"path_budget_ms", [](TrackingOptions& o, double v) { o.path_budget_ms = v; }}};
  const nlohmann::json table = option_table();
  int checked = 0;
  const auto check = [&](const auto& setters, const nlohmann::json& rows, auto options_type) {
    for (const nlohmann::json& row : rows) {
      const std::string name = row[0];
      ASSERT_EQ(setters.count(name), 1u) << name;
      for (const nlohmann::json& entry : row[2]) {
        decltype(options_type) options;
        setters.at(name)(options, table_value(entry[0]));
        const std::string problem = options.problem();
        EXPECT_EQ(problem.empty(), entry[1].get<bool>())
            << name << " = " << entry[0] << ": " << problem;
        const std::string field = name == "max_posture_steps" ? "posture.max_steps" : name;
        if (!problem.empty()) EXPECT_NE(problem.find("'" + field + "'"), std::string::npos);
        ++checked;
      }
    }
  };
  check(solver, table["solver"], SolverOptions());
  check(tracking, table["tracking"], TrackingOptions());
  EXPECT_GT(checked, 50);
}

TEST(OptionRules, TheDefaultsAreValidAndTheSolverRefusesWhatProblemNames) {
  EXPECT_EQ(RunOptions().problem(), "");
  EXPECT_EQ(SolverOptions().problem(), "");
  EXPECT_EQ(TrackingOptions().problem(), "");
  EXPECT_EQ(PostureOptions().problem(), "");
  const Robot robot = builtin_robot("ur5");
  auto backend = std::make_shared<CountingBackend>("count", 0.0, SolveStatus::kIterationLimit);
  const Solver solver({backend});
  SolverOptions options;
  options.lambda = -1.0;
  const SolveResult result =
      solver.solve(Objective(robot, robot.home()), robot.nominal_configuration(), options);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_EQ(result.message, options.problem());
  EXPECT_EQ(backend->runs, 0);
}

// A std::chrono duration sets the same budget as its milliseconds.
TEST(OptionRules, AChronoDurationIsTheBudgetInMilliseconds) {
  SolverOptions options;
  options.set_time_budget(std::chrono::microseconds(2500));
  EXPECT_EQ(options.time_budget_ms, 2.5);
  options.set_time_budget(std::chrono::seconds(2));
  EXPECT_EQ(options.time_budget_ms, 2000.0);
}

// The goal is the FK of `answer` (a configuration off the WAM's singularities, where the null
// space of J has a direction that lowers the cost); the backend always answers it, so every
// posture step converges without lowering the cost, and the step halves from 0.1 below 1e-3:
// 7 steps, each a run of at least 2 ms.
struct PostureCase {
  Robot robot = builtin_robot("wam7r");
  Eigen::VectorXd answer = (Eigen::VectorXd(7) << 0.3, 0.5, -0.4, 1.0, 0.2, 0.7, -0.3).finished();
  std::shared_ptr<CountingBackend> backend =
      std::make_shared<CountingBackend>("count", 2000.0, SolveStatus::kConverged, answer);
  SolverOptions options;

  PostureCase() {
    options.posture.kind = PostureKind::kPreferred;
    options.posture.preferred = Eigen::VectorXd::Constant(7, -1.0);
    options.posture.weights = Eigen::VectorXd::Ones(7);  // the model has no limits to weigh by
    options.posture.max_steps = 1000000;
  }
  SolveResult solve() const {
    return Solver({backend}).solve(Objective(robot, forward_kinematics(robot, answer)), answer,
                                   options);
  }
};

// Without a budget, the search default (5 ms) bounds the posture phase too: at most 1 + 5 / 2
// + 1 runs of 2 ms, where the steps alone would make 1 + 7.
TEST(OneDeadline, ThePostureDefaultBudgetBoundsThePosturePhase) {
  PostureCase unbounded;
  unbounded.options.time_budget_ms = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(unbounded.solve().converged());
  EXPECT_EQ(unbounded.backend->runs, 8);

  PostureCase by_default;
  ASSERT_TRUE(by_default.solve().converged());
  EXPECT_GE(by_default.backend->runs, 1);
  EXPECT_LE(by_default.backend->runs, 1 + static_cast<int>(kDefaultSearchBudgetMs / 2.0) + 1);

  PostureCase budgeted;
  budgeted.options.time_budget_ms = 3.0;
  ASSERT_TRUE(budgeted.solve().converged());
  EXPECT_LE(budgeted.backend->runs, 3);
}

// The posture's default bounds the posture phase alone: a first solve without a budget still
// makes all its restarts before it (6 runs of 2 ms that never converge, more than 5 ms).
TEST(OneDeadline, ThePostureDefaultLeavesTheSearchOfAFirstSolveUnbounded) {
  PostureCase failing;
  failing.backend = std::make_shared<CountingBackend>("count", 2000.0, SolveStatus::kLocalMinimum);
  failing.options.max_restarts = 5;
  EXPECT_FALSE(failing.solve().converged());
  EXPECT_EQ(failing.backend->runs, 6);
}

// λ has one owner per solve: every run of every backend of the chain, from the seed and from every
// restart, sees the one objective the Solver built with the override.
TEST(OneOwner, TheLambdaOverrideReachesEveryBackendThroughOneObjective) {
  const Robot robot = builtin_robot("ur5");
  auto first = std::make_shared<CountingBackend>("first", 0.0, SolveStatus::kLocalMinimum);
  auto second = std::make_shared<CountingBackend>("second", 0.0, SolveStatus::kLocalMinimum);
  SolverOptions options;
  options.lambda = 0.25;
  options.max_restarts = 3;
  const Objective objective(robot, robot.home());
  Solver({first, second}).solve(objective, robot.nominal_configuration(), options);
  ASSERT_EQ(first->runs, 4);
  ASSERT_EQ(second->runs, 4);
  std::set<const Objective*> built;
  for (const auto* backend : {first.get(), second.get()}) {
    for (double lambda : backend->lambdas) EXPECT_EQ(lambda, 0.25);
    built.insert(backend->objectives.begin(), backend->objectives.end());
  }
  EXPECT_EQ(built.size(), 1u);
  EXPECT_NE(*built.begin(), &objective);

  options.lambda.reset();
  first->objectives.clear();
  Solver({first}).solve(objective, robot.nominal_configuration(), options);
  for (const Objective* seen : first->objectives) EXPECT_EQ(seen, &objective);
}

// A 90° tilt of an axis goal is an err_angle of π/2 (not the 60° that the rotation angle of
// Err_R = √2 would read), with the goal's label; NaN errors stay NaN.
TEST(GoalAwareResults, AnAxisTiltedByNinetyDegreesReadsHalfPi) {
  const Robot robot = builtin_robot("ur5");
  const Eigen::VectorXd seed = robot.nominal_configuration();
  const Eigen::Matrix4d pose = forward_kinematics(robot, seed);
  const Eigen::Vector3d tool_axis = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d tilted = pose.topLeftCorner<3, 3>() * Eigen::Vector3d::UnitX();
  const Goal goal = Goal::axis(pose.topRightCorner<3, 1>(), tool_axis, tilted);
  auto backend = std::make_shared<CountingBackend>("count", 0.0, SolveStatus::kIterationLimit);
  SolverOptions options;
  options.max_restarts = 0;
  const SolveResult result = Solver({backend}).solve(Objective(robot, goal), seed, options);
  EXPECT_EQ(result.goal_label, "axis");
  EXPECT_NEAR(result.err_rot, std::numbers::sqrt2, 1e-12);
  EXPECT_NEAR(result.err_angle, std::numbers::pi / 2, 1e-12);

  options.lambda = -1.0;
  const SolveResult invalid = Solver({backend}).solve(Objective(robot, goal), seed, options);
  EXPECT_EQ(invalid.goal_label, "axis");
  EXPECT_TRUE(std::isnan(invalid.err_angle));
}

// A path of three poses that the backend never reaches: each point would make 1 warm start and
// 20 near restarts of at least 1 ms each.
struct TrackingCase {
  Robot robot = builtin_robot("ur5");
  std::shared_ptr<CountingBackend> backend =
      std::make_shared<CountingBackend>("count", 1000.0, SolveStatus::kLocalMinimum);
  SolverOptions options;
  TrackingOptions tracking;
  std::vector<TimedPose> path;

  TrackingCase() {
    options.max_restarts = 0;
    Eigen::Matrix4d far = robot.home();
    far(0, 3) += 10.0;
    for (int i = 0; i < 3; ++i) path.push_back({0.01 * i, far});
  }
  Trajectory track() const {
    return solve_trajectory(robot, path, Solver({backend}), options, robot.nominal_configuration(),
                            tracking);
  }
};

TEST(OneDeadline, APointsAttemptsStopAtItsBudget) {
  TrackingCase unbounded;
  unbounded.track();
  EXPECT_EQ(unbounded.backend->runs, 3 * 21);

  TrackingCase bounded;
  bounded.tracking.point_budget_ms = 3.0;
  const Trajectory trajectory = bounded.track();
  EXPECT_GE(bounded.backend->runs, 3);
  EXPECT_LE(bounded.backend->runs, 3 * 4);
  for (const TrajectoryPoint& point : trajectory.points) {
    EXPECT_EQ(point.status, SolveStatus::kTimeLimit);
  }

  TrackingCase by_solver_budget;  // unset, the point's budget is the Solver's
  by_solver_budget.options.time_budget_ms = 3.0;
  by_solver_budget.track();
  EXPECT_LE(by_solver_budget.backend->runs, 3 * 4);
}

TEST(OneDeadline, ThePathStopsAtItsBudget) {
  TrackingCase bounded;
  bounded.tracking.path_budget_ms = 4.0;
  const Trajectory trajectory = bounded.track();
  EXPECT_GE(bounded.backend->runs, 1);
  EXPECT_LE(bounded.backend->runs, 5);
  ASSERT_EQ(trajectory.points.size(), 3u);
  for (const TrajectoryPoint& point : trajectory.points) {
    EXPECT_EQ(point.status, SolveStatus::kTimeLimit);
  }
  // The points after the budget were not solved: the robot holds its seed.
  EXPECT_EQ(trajectory.points.front().phase, TrackingPhase::kWarmStart);
  EXPECT_EQ(trajectory.points.back().phase, TrackingPhase::kNotSolved);
  EXPECT_EQ(trajectory.points.back().iterations, 0);
  EXPECT_TRUE(trajectory.points.back().q.isApprox(bounded.robot.nominal_configuration()));
}

}  // namespace
}  // namespace screwik
