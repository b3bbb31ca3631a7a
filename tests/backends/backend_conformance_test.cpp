// The conformance suite (tests/support/backend_conformance.hpp) over every backend this build
// has: the native lm and the peers (Ceres, NLopt, KDL). Cases whose library this build lacks are
// left out. (The paper's nr, ccd, iccd and niccd have their own tests in tests/backends/native.)
#include "support/backend_conformance.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace screwik::conformance {
namespace {

// Every peer and lm; the iteration bounds are enough for the paper's WAM7R goal from Θ_in and
// for the random UR5 targets solved concurrently.
const std::vector<BackendCase> kAll = {{"lm", 100, 100},
                                       {"ceres-lm", 200, 100},
                                       {"ceres-dogleg", 200, 100},
                                       {"nlopt-lbfgs", 1000, 1000},
                                       {"nlopt-slsqp", 1000, 1000},
                                       {"nlopt-tnewton", 1000, 1000},
                                       {"kdl-nr-jl", 500, 300},
                                       {"kdl-lma", 500, 300}};
// KDL's trace has one entry per slice, and KDL cannot meet the strict tolerance (kdl_test.cpp).
const std::vector<BackendCase> kIterationTracing(kAll.begin(), kAll.end() - 2);

INSTANTIATE_TEST_SUITE_P(Builtin, BackendTest, ::testing::ValuesIn(registered(kAll)));
INSTANTIATE_TEST_SUITE_P(Builtin, IterationTracingBackendTest,
                         ::testing::ValuesIn(registered(kIterationTracing)));
INSTANTIATE_TEST_SUITE_P(Builtin, PaperGoalsTest,
                         ::testing::ValuesIn(registered(kIterationTracing)));

// Observed of 60 (UR5, WAM7R): lm 52, 60; Ceres LM 51, 60; dogleg 52, 60; NLopt L-BFGS 53, 60;
// SLSQP 54, 59; truncated Newton 53, 60; KDL NR_JL 49, 60; LMA 54, 60.
INSTANTIATE_TEST_SUITE_P(Builtin, RandomTargetsTest,
                         ::testing::ValuesIn(registered<BoundedCase>({
                             {"lm", "ur5", 100, 49},
                             {"lm", "wam7r", 100, 57},
                             {"ceres-lm", "ur5", 200, 49},
                             {"ceres-lm", "wam7r", 200, 57},
                             {"ceres-dogleg", "ur5", 200, 49},
                             {"ceres-dogleg", "wam7r", 200, 57},
                             {"nlopt-lbfgs", "ur5", 1000, 49},
                             {"nlopt-lbfgs", "wam7r", 1000, 57},
                             {"nlopt-slsqp", "ur5", 1000, 51},
                             {"nlopt-slsqp", "wam7r", 1000, 57},
                             {"nlopt-tnewton", "ur5", 1000, 50},
                             {"nlopt-tnewton", "wam7r", 1000, 57},
                             {"kdl-nr-jl", "ur5", 300, 45},
                             {"kdl-nr-jl", "wam7r", 300, 57},
                             {"kdl-lma", "ur5", 300, 51},
                             {"kdl-lma", "wam7r", 300, 57},
                         })));

// Observed of 30: lm 10; Ceres LM 14, dogleg 12; NLopt L-BFGS 5, SLSQP 8, truncated Newton 4;
// NR_JL 11.
INSTANTIATE_TEST_SUITE_P(Builtin, JointLimitsTest,
                         ::testing::ValuesIn(registered<BoundedCase>({
                             {"lm", "ur5-limited", 100, 7},
                             {"ceres-lm", "ur5-limited", 100, 9},
                             {"ceres-dogleg", "ur5-limited", 100, 9},
                             {"nlopt-lbfgs", "ur5-limited", 1000, 2},
                             {"nlopt-slsqp", "ur5-limited", 1000, 2},
                             {"nlopt-tnewton", "ur5-limited", 1000, 2},
                             {"kdl-nr-jl", "ur5-limited", 300, 8},
                         })));

// The least successes of 20 expected of a goal case. lm, the default, reaches every goal. The
// others keep a margin, because which hard case a solver finishes within its iterations depends
// on the compiler's last bits (clang -O1 missed one ccd axis goal that g++ reaches): one miss on
// the other goals (two for the pure coordinate descents), and on the full pose, where 20 restarts
// of 1,000 sweeps do not always reach 1e-5, the observed counts minus 3 (ccd 15 on ur5, 12 on
// stanford; iccd 16, 12; KDL's LMA 19 on stanford, and 18 of its weighted goals there).
int min_goal_successes(const std::string& backend, GoalKind goal, const std::string& robot) {
  if (backend == "lm") return 20;
  if (backend == "kdl-lma" && robot == "stanford" && goal == GoalKind::kWeighted) return 15;
  if (goal != GoalKind::kPose) return backend == "ccd" || backend == "iccd" ? 18 : 19;
  if (backend == "ccd") return robot == "ur5" ? 12 : 9;
  if (backend == "iccd") return robot == "ur5" ? 13 : 9;
  if (backend == "kdl-lma" && robot == "stanford") return 16;
  return 20;
}

// The goals each backend claims, with the iterations its goal cases get.
struct Claim {
  const char* backend;
  int max_iterations;
  std::vector<GoalKind> goals;
};

std::vector<Claim> goal_claims() {
  const std::vector<GoalKind> sinusoidal = {GoalKind::kPose, GoalKind::kPosition,
                                            GoalKind::kOrientation, GoalKind::kAxis};
  std::vector<GoalKind> every = sinusoidal;
  every.push_back(GoalKind::kBounded);
  every.push_back(GoalKind::kWeighted);
  return {{"lm", 100, every},
          {"nr", 100, every},
          {"ccd", 1000, sinusoidal},
          {"iccd", 1000, sinusoidal},
          {"niccd", 200, sinusoidal},
          {"ceres-lm", 200, every},
          {"ceres-dogleg", 200, every},
          {"nlopt-lbfgs", 1000, every},
          {"nlopt-slsqp", 1000, every},
          {"nlopt-tnewton", 1000, every},
          {"kdl-lma",
           300,
           {GoalKind::kPose, GoalKind::kPosition, GoalKind::kOrientation, GoalKind::kWeighted}},
          {"kdl-nr-jl", 300, {GoalKind::kPose}}};
}

// A backend's goal_problem is empty for exactly the goals it claims (compare and the chains rely
// on it to choose backends).
TEST(GoalClaims, MatchGoalProblem) {
  for (const Claim& claim : goal_claims()) {
    if (!registry().contains(claim.backend)) continue;
    const std::unique_ptr<Backend> backend = registry().make(claim.backend);
    for (const GoalKind goal : {GoalKind::kPose, GoalKind::kPosition, GoalKind::kOrientation,
                                GoalKind::kAxis, GoalKind::kBounded, GoalKind::kWeighted}) {
      const bool claimed =
          std::find(claim.goals.begin(), claim.goals.end(), goal) != claim.goals.end();
      const std::string problem = backend->goal_problem(goal);
      EXPECT_EQ(problem.empty(), claimed)
          << claim.backend << "/" << to_string(goal) << ": " << problem;
    }
  }
}

// Every goal kind through every backend that claims it, on a revolute (ur5) and a mixed (stanford)
// robot.
std::vector<GoalCase> goal_cases() {
  std::vector<GoalCase> cases;
  for (const Claim& claim : goal_claims()) {
    for (const GoalKind goal : claim.goals) {
      for (const char* robot : {"ur5", "stanford"}) {
        cases.push_back({claim.backend, goal, robot, claim.max_iterations,
                         min_goal_successes(claim.backend, goal, robot)});
      }
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Builtin, GoalsTest, ::testing::ValuesIn(registered(goal_cases())));

INSTANTIATE_TEST_SUITE_P(Builtin, UnsupportedGoalTest,
                         ::testing::ValuesIn(registered<UnsupportedGoalCase>({
                             {"kdl-lma", GoalKind::kAxis},
                             {"kdl-lma", GoalKind::kBounded},
                             {"kdl-nr-jl", GoalKind::kPosition},
                             {"kdl-nr-jl", GoalKind::kOrientation},
                             {"kdl-nr-jl", GoalKind::kAxis},
                             {"kdl-nr-jl", GoalKind::kBounded},
                             {"kdl-nr-jl", GoalKind::kWeighted},
                             {"ccd", GoalKind::kBounded},
                             {"iccd", GoalKind::kWeighted},
                             {"niccd", GoalKind::kBounded},
                             {"niccd", GoalKind::kWeighted},
                         })));

}  // namespace
}  // namespace screwik::conformance
