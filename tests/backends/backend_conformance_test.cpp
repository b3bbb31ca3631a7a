// What every peer backend (Ceres, NLopt, KDL) and the native "lm" must do, judged by screwik's
// own forward kinematics of the returned Θ, never by the backend's claim: registration, settings
// and input validation, the time budget, SolveOptions::lambda, random reachable UR5 and WAM7R
// targets, joint limits as bounds, and concurrent solves. Each case names a backend and the
// bounds observed for it; cases whose library this build lacks are left out. What is particular
// to one backend stays in its own test file (lm: niccd/levenberg_marquardt_test.cpp).
#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <ostream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "screwik/backends.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/paper_reference.hpp"
#include "support/random_robots.hpp"
#include "support/solve_checks.hpp"

namespace screwik {
namespace {

using test::reaches;
using test::standard_options;

const BackendRegistry& registry() {
  static const bool registered = (register_builtin_backends(), true);
  (void)registered;
  return BackendRegistry::global();
}

// The cases of `all` whose backend this build registered.
template <typename Case>
std::vector<Case> built(const std::vector<Case>& all) {
  std::vector<Case> cases;
  for (const Case& c : all) {
    if (registry().contains(c.backend)) cases.push_back(c);
  }
  return cases;
}

// A UR5 whose joints are limited to ±2 rad, so that the bounds matter.
Robot limited_ur5() {
  const Robot ur5 = builtin_robot("ur5");
  std::vector<Joint> joints = ur5.joints();
  for (Joint& joint : joints) joint.with_limits(-2.0, 2.0);
  return Robot("ur5-limited", joints, ur5.home(), ur5.length_unit());
}

struct BackendCase {
  const char* backend;
  int max_iterations;         // enough for the paper's WAM7R goal from Θ_in
  int concurrent_iterations;  // for the random UR5 targets solved concurrently
};

void PrintTo(const BackendCase& c, std::ostream* out) { *out << c.backend; }

class PeerBackendTest : public ::testing::TestWithParam<BackendCase> {
 protected:
  std::unique_ptr<Backend> backend() const { return registry().make(GetParam().backend); }
  std::string name() const { return GetParam().backend; }
};

TEST_P(PeerBackendTest, IsRegisteredWithADescription) {
  bool found = false;
  for (const BackendInfo& info : registry().list()) {
    if (info.name == name()) found = !info.description.empty();
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(backend()->name(), name());
}

TEST_P(PeerBackendTest, UnknownSettingIsAnInputErrorNamingBackendAndKey) {
  const auto solver = backend();
  try {
    solver->check_settings({{"no_such_key", "1"}});
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(name()), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("no_such_key"), std::string::npos) << error.what();
  }

  const Robot robot = builtin_robot("ur5");
  const Objective objective(robot, robot.home());
  SolveOptions options;
  options.settings = {{"no_such_key", "1"}};
  const SolveResult result = solver->solve(objective, Eigen::VectorXd::Zero(6), options);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("no_such_key"), std::string::npos) << result.message;
}

TEST_P(PeerBackendTest, RejectsABadSeedAndAForeignWorkspace) {
  const Robot robot = builtin_robot("ur5");
  const Objective objective(robot, robot.home());
  const auto solver = backend();
  EXPECT_EQ(solver->solve(objective, Eigen::VectorXd::Zero(5)).status, SolveStatus::kInvalidInput);
  Eigen::VectorXd nan_seed = Eigen::VectorXd::Zero(6);
  nan_seed[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver->solve(objective, nan_seed).status, SolveStatus::kInvalidInput);
  const Robot wam = builtin_robot("wam7r");
  auto wrong = solver->make_workspace(wam);
  SolveResult result;
  solver->solve(objective, Eigen::VectorXd::Zero(6), {}, *wrong, result);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
}

// A spent budget (0 ms, so that the test does not depend on the machine's speed) and no
// iteration bound to speak of, from a seed that does not meet the tolerances: the status must
// say that time ran out.
TEST_P(PeerBackendTest, ReportsTheTimeLimitWhenTheBudgetIsSpent) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  const Objective objective(robot, paper.T_goal_computed);
  SolveOptions options = standard_options(1000000);
  options.time_budget_ms = 0.0;
  const SolveResult result = backend()->solve(objective, paper.theta_in.at("in"), options);
  EXPECT_EQ(result.status, SolveStatus::kTimeLimit) << result.brief_report();
  EXPECT_TRUE(result.q.allFinite());
}

// SolveOptions::lambda replaces the objective's λ (eq. 22): the reported f is computed with it,
// and a λ that is not > 0 is invalid input.
TEST_P(PeerBackendTest, UsesTheGivenLambda) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  const Objective objective(robot, paper.T_goal_computed);
  SolveOptions options = standard_options(GetParam().max_iterations);
  options.lambda = 1e-4;
  const SolveResult result = backend()->solve(objective, paper.theta_in.at("in"), options);
  ASSERT_TRUE(result.converged()) << result.brief_report();
  const Eigen::Matrix4d pose = forward_kinematics(robot, result.q);
  const Eigen::Matrix4d& target = objective.target();
  const double f =
      (pose.topLeftCorner<3, 3>() - target.topLeftCorner<3, 3>()).squaredNorm() +
      1e-4 * (pose.topRightCorner<3, 1>() - target.topRightCorner<3, 1>()).squaredNorm();
  EXPECT_NEAR(result.f, f, 1e-12 * (1.0 + f));

  options.lambda = -1.0;
  EXPECT_EQ(backend()->solve(objective, paper.theta_in.at("in"), options).status,
            SolveStatus::kInvalidInput);
}

// Two threads, one workspace each, solving the same targets as a serial run: identical Θ.
TEST_P(PeerBackendTest, ConcurrentSolvesMatchSerialOnes) {
  const Robot robot = builtin_robot("ur5");
  const auto solver = backend();
  std::mt19937_64 rng(99);
  std::vector<Objective> objectives;
  std::vector<Eigen::VectorXd> seeds;
  for (int k = 0; k < 16; ++k) {
    objectives.emplace_back(robot,
                            forward_kinematics(robot, test::random_configuration(robot, rng)));
    seeds.push_back(test::random_configuration(robot, rng));
  }
  const SolveOptions options = standard_options(GetParam().concurrent_iterations);
  const auto run = [&](std::vector<Eigen::VectorXd>& out) {
    auto workspace = solver->make_workspace(robot);
    SolveResult result;
    for (std::size_t k = 0; k < objectives.size(); ++k) {
      solver->solve(objectives[k], seeds[k], options, *workspace, result);
      out.push_back(result.q);
    }
  };
  std::vector<Eigen::VectorXd> serial, first, second;
  run(serial);
  std::thread a(run, std::ref(first));
  std::thread b(run, std::ref(second));
  a.join();
  b.join();
  for (std::size_t k = 0; k < serial.size(); ++k) {
    EXPECT_EQ(first[k], serial[k]) << k;
    EXPECT_EQ(second[k], serial[k]) << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Peers, PeerBackendTest,
                         ::testing::ValuesIn(built<BackendCase>({{"lm", 100, 100},
                                                                 {"ceres-lm", 200, 100},
                                                                 {"ceres-dogleg", 200, 100},
                                                                 {"nlopt-lbfgs", 1000, 1000},
                                                                 {"nlopt-slsqp", 1000, 1000},
                                                                 {"nlopt-tnewton", 1000, 1000},
                                                                 {"kdl-nr-jl", 500, 300},
                                                                 {"kdl-lma", 500, 300}})));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PeerBackendTest);

// The backends whose trace starts at the seed and ends at the returned Θ, one entry per
// iteration (KDL's trace has one entry per slice: see kdl_test.cpp).
class IterationTracingBackendTest : public PeerBackendTest {};

// From the paper's seeds these backends reach the goals of Tables 3–4 at the default (strict)
// tolerance. UR5 from Θ_in1 and Θ_in2 is where local methods part ways (the paper's NR fails
// from Θ_in2): whether a backend gets there or stops short depends on λ (eq. 75), so for UR5
// only the honesty of the report is asserted. (KDL cannot meet the strict tolerance:
// kdl_test.cpp.)
TEST_P(IterationTracingBackendTest, ReachesPaperGoalsAndReportsUr5Truthfully) {
  const auto solver = backend();
  for (const test::PaperRobot& paper : test::paper_robots()) {
    if (!paper.has_goal) continue;
    const Robot robot = builtin_robot(paper.builtin_name);
    const Objective objective(robot, paper.T_goal_computed);
    for (const auto& [seed_name, seed] : paper.theta_in) {
      SCOPED_TRACE(paper.paper_name + " from " + seed_name);
      SolveOptions options;
      options.max_iterations = GetParam().max_iterations;
      const SolveResult result = solver->solve(objective, seed, options);
      EXPECT_EQ(result.converged(), reaches(objective, result, options)) << result.brief_report();
      if (paper.builtin_name != "ur5") {
        EXPECT_TRUE(result.converged()) << result.brief_report();
      } else if (!result.converged()) {
        EXPECT_TRUE(result.status == SolveStatus::kLocalMinimum ||
                    result.status == SolveStatus::kIterationLimit)
            << result.brief_report();
      }
    }
  }
}

TEST_P(IterationTracingBackendTest, WrapsContinuousJoints) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  const Objective objective(robot, paper.T_goal_computed);
  // The paper's seed shifted by whole turns: the same pose, far outside (−π, π].
  const Eigen::VectorXd seed = paper.theta_in.at("in").array() + 4.0 * std::numbers::pi;
  const SolveResult result =
      backend()->solve(objective, seed, standard_options(GetParam().max_iterations));
  ASSERT_TRUE(result.converged()) << result.brief_report();
  EXPECT_LE(result.q.cwiseAbs().maxCoeff(), std::numbers::pi);
}

TEST_P(IterationTracingBackendTest, RecordsATraceFromTheSeed) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  const Objective objective(robot, paper.T_goal_computed);
  SolveOptions options = standard_options(GetParam().max_iterations);
  options.record_trace = true;
  const SolveResult result = backend()->solve(objective, paper.theta_in.at("in"), options);
  ASSERT_TRUE(result.converged()) << result.brief_report();
  ASSERT_EQ(static_cast<int>(result.trace.size()), result.iterations + 1);
  EXPECT_EQ(result.trace.front().iteration, 0);
  // The last entry is the returned Θ before continuous joints were wrapped: equal up to rounding.
  EXPECT_NEAR(result.trace.back().err_rot, result.err_rot, 1e-12);
  EXPECT_NEAR(result.trace.back().err_pos, result.err_pos, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Peers, IterationTracingBackendTest,
                         ::testing::ValuesIn(built<BackendCase>({{"lm", 100, 100},
                                                                 {"ceres-lm", 200, 100},
                                                                 {"ceres-dogleg", 200, 100},
                                                                 {"nlopt-lbfgs", 1000, 1000},
                                                                 {"nlopt-slsqp", 1000, 1000},
                                                                 {"nlopt-tnewton", 1000, 1000}})));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(IterationTracingBackendTest);

struct BoundedCase {
  const char* backend;
  const char* robot;
  int max_iterations;
  int min_successes;  // observed minus a margin, see the tests
};

void PrintTo(const BoundedCase& c, std::ostream* out) { *out << c.backend << " on " << c.robot; }

constexpr int kTargets = 60;

class RandomTargetsTest : public ::testing::TestWithParam<BoundedCase> {};

// Random reachable targets from random seeds at the standard tolerance. The success counts are
// deterministic (iteration-bounded, no time budget); the bounds are the observed counts minus 3.
TEST_P(RandomTargetsTest, ReachesMostRandomTargetsAndClaimsOnlyTrueSuccesses) {
  const BoundedCase& c = GetParam();
  const Robot robot = builtin_robot(c.robot);
  const auto solver = registry().make(c.backend);
  auto workspace = solver->make_workspace(robot);
  const SolveOptions options = standard_options(c.max_iterations);
  std::mt19937_64 rng(20240601);
  int successes = 0;
  for (int k = 0; k < kTargets; ++k) {
    const Objective objective(robot,
                              forward_kinematics(robot, test::random_configuration(robot, rng)));
    const Eigen::VectorXd seed = test::random_configuration(robot, rng);
    SolveResult result;
    solver->solve(objective, seed, options, *workspace, result);
    const bool reached = reaches(objective, result, options);
    EXPECT_EQ(result.converged(), reached) << result.brief_report();
    EXPECT_EQ(result.backend, c.backend);
    successes += reached ? 1 : 0;
  }
  EXPECT_GE(successes, c.min_successes);
}

// Observed of 60 (UR5, WAM7R): lm 52, 60; Ceres LM 51, 60; dogleg 52, 60; NLopt L-BFGS 53, 60;
// SLSQP 54, 59; truncated Newton 53, 60; KDL NR_JL 49, 60; LMA 54, 60.
INSTANTIATE_TEST_SUITE_P(Peers, RandomTargetsTest,
                         ::testing::ValuesIn(built<BoundedCase>({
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
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RandomTargetsTest);

// The backends that take the joint limits as bounds (KDL's LMA ignores them: see kdl_test.cpp).
class JointLimitsTest : public ::testing::TestWithParam<BoundedCase> {};

TEST_P(JointLimitsTest, KeepsEveryIterateWithinJointLimits) {
  const BoundedCase& c = GetParam();
  const Robot robot = limited_ur5();
  const auto solver = registry().make(c.backend);
  auto workspace = solver->make_workspace(robot);
  const SolveOptions options = standard_options(c.max_iterations);
  std::mt19937_64 rng(7);
  int successes = 0;
  for (int k = 0; k < 30; ++k) {
    const Objective objective(robot,
                              forward_kinematics(robot, test::random_configuration(robot, rng)));
    // Seeds outside the limits are clamped into them.
    const Eigen::VectorXd seed = 1.5 * test::random_configuration(robot, rng);
    SolveResult result;
    solver->solve(objective, seed, options, *workspace, result);
    EXPECT_TRUE(robot.within_limits(result.q)) << result.q.transpose();
    EXPECT_EQ(result.converged(), reaches(objective, result, options)) << result.brief_report();
    successes += result.converged() ? 1 : 0;
  }
  EXPECT_GE(successes, c.min_successes);
}

// Observed of 30: lm 10; Ceres LM 14, dogleg 12; NLopt L-BFGS 5, SLSQP 8, truncated Newton 4;
// NR_JL 11.
INSTANTIATE_TEST_SUITE_P(Peers, JointLimitsTest,
                         ::testing::ValuesIn(built<BoundedCase>({
                             {"lm", "ur5-limited", 100, 7},
                             {"ceres-lm", "ur5-limited", 100, 9},
                             {"ceres-dogleg", "ur5-limited", 100, 9},
                             {"nlopt-lbfgs", "ur5-limited", 1000, 2},
                             {"nlopt-slsqp", "ur5-limited", 1000, 2},
                             {"nlopt-tnewton", "ur5-limited", 1000, 2},
                             {"kdl-nr-jl", "ur5-limited", 300, 8},
                         })));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(JointLimitsTest);

}  // namespace
}  // namespace screwik
