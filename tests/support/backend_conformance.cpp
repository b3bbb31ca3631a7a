#include "support/backend_conformance.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "screwik/backends.hpp"
#include "screwik/error.hpp"
#include "screwik/lie_group.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/solver.hpp"
#include "screwik/verification.hpp"
#include "support/paper_reference.hpp"
#include "support/random_robots.hpp"
#include "support/solve_checks.hpp"

namespace screwik::conformance {
namespace {

using test::reaches;
using test::standard_options;

// A reachable goal of `kind` around the tool pose `pose` (sample k of a test): Goal::met_by, or
//   bounded: even k, the pose turned about the tool's z (tool frame) or the base's z (base frame)
//            with that rotation free; odd k, the pose moved within a box of ±0.002 L with an
//            exact orientation;
//   weighted: even k, the turned pose with weights (1, 1, 1, 1, 1, 0); odd k, the pose with
//            weights 1;
// in the tool frame for k = 0, 1 mod 4 and the base frame otherwise.
Goal reachable_goal(GoalKind kind, const Robot& robot, const Eigen::Matrix4d& pose, int k,
                    std::mt19937_64& rng) {
  if (kind != GoalKind::kBounded && kind != GoalKind::kWeighted) {
    return Goal::met_by(kind, pose, test::random_unit_vector(rng));
  }
  const ErrorFrame frame = k % 4 < 2 ? ErrorFrame::kTool : ErrorFrame::kBase;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::Matrix4d goal = pose;
  Vector6d components;
  constexpr double kFree = std::numeric_limits<double>::infinity();
  if (k % 2 == 0) {
    const Eigen::Matrix3d turn = exp_so3(Eigen::Vector3d(0, 0, 3.0 * unit(rng)));
    goal.topLeftCorner<3, 3>() = frame == ErrorFrame::kTool
                                     ? Eigen::Matrix3d(pose.topLeftCorner<3, 3>() * turn)
                                     : Eigen::Matrix3d(turn * pose.topLeftCorner<3, 3>());
    components << 0, 0, 0, 0, 0, kind == GoalKind::kBounded ? kFree : 0.0;
    if (kind == GoalKind::kWeighted) components.head<5>().setOnes();
  } else if (kind == GoalKind::kBounded) {
    const double box = 0.002 * robot.length_scale();
    goal.topRightCorner<3, 1>() += 0.8 * box * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    components << box, box, box, 0, 0, 0;
  } else {
    components.setOnes();
  }
  return kind == GoalKind::kBounded ? Goal::bounded(goal, components, frame)
                                    : Goal::weighted(goal, components, frame);
}

// The component test of a bounded or weighted goal, from its definition with Eigen's AngleAxis
// (not screwik's log_so3): |e_k| ≤ b_k + tol_k for every constrained component.
bool meets_components(const Robot& robot, const Goal& goal, const Eigen::VectorXd& q,
                      const PoseTolerance& tolerance) {
  const Eigen::Matrix4d T = forward_kinematics(robot, q);
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>(), R_e = goal.rotation();
  const Eigen::Vector3d dp = T.topRightCorner<3, 1>() - goal.position();
  const bool tool = goal.error_frame() == ErrorFrame::kTool;
  const Eigen::AngleAxisd turn(tool ? Eigen::Matrix3d(R_e.transpose() * R)
                                    : Eigen::Matrix3d(R * R_e.transpose()));
  Vector6d e;
  e << (tool ? Eigen::Vector3d(R_e.transpose() * dp) : dp), turn.angle() * turn.axis();
  for (int k = 0; k < 6; ++k) {
    const double tol = k < 3 ? tolerance.pos : rotation_angle(tolerance.rot);
    if (goal.weights()[k] > 0.0 && std::abs(e[k]) > goal.bounds()[k] + tol) return false;
  }
  return robot.within_limits(q);
}

// A UR5 whose joints are limited to ±2 rad, so that the bounds matter.
Robot limited_ur5() {
  const Robot ur5 = builtin_robot("ur5");
  std::vector<Joint> joints = ur5.joints();
  for (Joint& joint : joints) joint.with_limits(-2.0, 2.0);
  return Robot("ur5-limited", joints, ur5.home(), ur5.length_unit());
}

TEST_P(BackendTest, IsRegisteredWithADescription) {
  bool found = false;
  for (const BackendInfo& info : registry().list()) {
    if (info.name == name()) found = !info.description.empty();
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(backend()->name(), name());
}

// Options are parsed and checked once, when the backend is made.
TEST_P(BackendTest, UnknownSettingIsAnInputErrorNamingBackendAndKey) {
  try {
    registry().make(name(), BackendSettings{{"no_such_key", "1"}});
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(name()), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("no_such_key"), std::string::npos) << error.what();
  }
}

// Options of a type the backend does not take are an error, not silently ignored.
TEST_P(BackendTest, OptionsOfAnotherTypeAreAnInputError) {
  struct NotAnyBackendsOptions {
    int value = 1;
  };
  try {
    registry().make(name(), NotAnyBackendsOptions{});
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(name()), std::string::npos) << error.what();
  }
}

TEST_P(BackendTest, RejectsABadSeed) {
  const Robot robot = builtin_robot("ur5");
  const Objective objective(robot, robot.home());
  const auto solver = backend();
  EXPECT_EQ(solver->solve(objective, Eigen::VectorXd::Zero(5)).status, SolveStatus::kInvalidInput);
  Eigen::VectorXd nan_seed = Eigen::VectorXd::Zero(6);
  nan_seed[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver->solve(objective, nan_seed).status, SolveStatus::kInvalidInput);
}

// A workspace belongs to one robot, told by content (UR5 and the Stanford Arm both have 6
// joints), and to one backend.
TEST_P(BackendTest, RejectsAWorkspaceMadeForAnotherRobotOrByAnotherBackend) {
  const Robot ur5 = builtin_robot("ur5");
  const Robot stanford = builtin_robot("stanford");
  const Objective objective(ur5, ur5.home());
  const auto solver = backend();
  SolveResult result;
  const auto for_stanford = solver->make_workspace(stanford);
  solver->solve(objective, ur5.nominal_configuration(), {}, *for_stanford, result);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find("'stanford'"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("'ur5'"), std::string::npos) << result.message;

  const auto other = registry().make(name() == "nr" ? "lm" : "nr");
  const auto by_other = other->make_workspace(ur5);
  solver->solve(objective, ur5.nominal_configuration(), {}, *by_other, result);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find(other->name()), std::string::npos) << result.message;

  // The right workspace still works after the refusals.
  const auto own = solver->make_workspace(ur5);
  solver->solve(objective, ur5.nominal_configuration(), {}, *own, result);
  EXPECT_NE(result.status, SolveStatus::kInvalidInput) << result.brief_report();
}

// A workspace keeps nothing of a solve's objective: solving through it after that objective
// (and the robot copy it referred to) is gone works as with a fresh workspace.
TEST_P(BackendTest, AWorkspaceOutlivesTheObjectsOfEachSolve) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  const auto solver = backend();
  const auto workspace = solver->make_workspace(robot);
  const RunOptions options = standard_options(GetParam().max_iterations);
  SolveResult result;
  {
    const Robot copy = robot;
    const Objective gone(copy, copy.home());
    solver->solve(gone, paper.theta_in.at("in"), options, *workspace, result);
  }
  const Objective objective(robot, paper.T_goal_computed);
  solver->solve(objective, paper.theta_in.at("in"), options, *workspace, result);
  const SolveResult fresh = solver->solve(objective, paper.theta_in.at("in"), options);
  EXPECT_EQ(result.q, fresh.q);
  EXPECT_EQ(result.status, fresh.status);
}

// A spent budget (0 ms, so that the test does not depend on the machine's speed) and no
// iteration bound to speak of, from a seed that does not meet the tolerances: the status must
// say that time ran out, after the one step that a budget of 0 means (the mechanism that keeps
// every backend's overrun to about one step).
TEST_P(BackendTest, ReportsTheTimeLimitWhenTheBudgetIsSpent) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  const Objective objective(robot, paper.T_goal_computed);
  RunOptions options = standard_options(1000000);
  options.time_budget_ms = 0.0;
  const SolveResult result = backend()->solve(objective, paper.theta_in.at("in"), options);
  EXPECT_EQ(result.status, SolveStatus::kTimeLimit) << result.brief_report();
  EXPECT_LE(result.iterations, 1) << result.brief_report();
  EXPECT_TRUE(result.q.allFinite());
}

// A stop (RunOptions::stop) requested before the run ends it at its first check: no iteration,
// or at most one unit of work (NLopt's first evaluations; KDL checks before its first slice), on
// an unreachable goal at tolerances of 0 and a billion iterations. (A stop from another thread
// during a run: search_test.cpp.)
TEST_P(BackendTest, AStopRequestedBeforeTheRunEndsIt) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  const Eigen::Matrix4d far = test::out_of_reach(paper.T_goal_computed);
  RunOptions options = test::to_the_iteration_limit(1000000000);
  std::stop_source source;
  source.request_stop();
  options.stop = source.get_token();
  const SolveResult result =
      backend()->solve(Objective(robot, far), paper.theta_in.at("in"), options);
  EXPECT_EQ(result.status, SolveStatus::kStopped) << result.brief_report();
  EXPECT_LE(result.iterations, 10) << result.brief_report();
  EXPECT_TRUE(result.q.allFinite());
}

// A backend uses the objective's λ (eq. 22), the one Objective::lambda() gives: the reported f is
// computed with it.
TEST_P(BackendTest, UsesTheObjectivesLambda) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  const Objective objective(robot, paper.T_goal_computed, 1e-4);
  const RunOptions options = standard_options(GetParam().max_iterations);
  const SolveResult result = backend()->solve(objective, paper.theta_in.at("in"), options);
  ASSERT_TRUE(result.converged()) << result.brief_report();
  const Eigen::Matrix4d pose = forward_kinematics(robot, result.q);
  const Eigen::Matrix4d& target = objective.target();
  const double f =
      (pose.topLeftCorner<3, 3>() - target.topLeftCorner<3, 3>()).squaredNorm() +
      1e-4 * (pose.topRightCorner<3, 1>() - target.topRightCorner<3, 1>()).squaredNorm();
  EXPECT_NEAR(result.f, f, 1e-12 * (1.0 + f));
}

// Two threads, one workspace each, solving the same targets as a serial run: identical Θ.
TEST_P(BackendTest, ConcurrentSolvesMatchSerialOnes) {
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
  const RunOptions options = standard_options(GetParam().concurrent_iterations);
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

// From the paper's seeds these backends reach the goals of Tables 3–4 at the default (strict)
// tolerance. UR5 from Θ_in1 and Θ_in2 is where local methods part ways (the paper's NR fails
// from Θ_in2): whether a backend gets there or stops short depends on λ (eq. 75), so for UR5
// only the honesty of the report is asserted. (KDL cannot meet the strict tolerance:
// kdl_test.cpp.)
TEST_P(PaperGoalsTest, ReachesPaperGoalsAndReportsUr5Truthfully) {
  const auto solver = backend();
  for (const test::PaperRobot& paper : test::paper_robots()) {
    if (!paper.has_goal) continue;
    const Robot robot = builtin_robot(paper.builtin_name);
    const Objective objective(robot, paper.T_goal_computed);
    for (const auto& [seed_name, seed] : paper.theta_in) {
      SCOPED_TRACE(paper.paper_name + " from " + seed_name);
      RunOptions options;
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
  RunOptions options = standard_options(GetParam().max_iterations);
  options.record_trace = true;
  const SolveResult result = backend()->solve(objective, paper.theta_in.at("in"), options);
  ASSERT_TRUE(result.converged()) << result.brief_report();
  ASSERT_EQ(static_cast<int>(result.trace.size()), result.iterations + 1);
  EXPECT_EQ(result.trace.front().iteration, 0);
  EXPECT_EQ(result.trace.front().step, steps::kNone);
  for (const TraceEntry& entry : result.trace) EXPECT_GT(std::strlen(to_string(entry.step)), 0u);
  // The last entry is the returned Θ before continuous joints were wrapped: equal up to rounding.
  EXPECT_NEAR(result.trace.back().err_rot, result.err_rot, 1e-12);
  EXPECT_NEAR(result.trace.back().err_pos, result.err_pos, 1e-9);
}

constexpr int kTargets = 60;

// Random reachable targets from random seeds at the standard tolerance. The success counts are
// deterministic (iteration-bounded, no time budget); the bounds are the observed counts minus 3.
TEST_P(RandomTargetsTest, ReachesMostRandomTargetsAndClaimsOnlyTrueSuccesses) {
  const BoundedCase& c = GetParam();
  const Robot robot = builtin_robot(c.robot);
  const auto solver = registry().make(c.backend);
  auto workspace = solver->make_workspace(robot);
  const RunOptions options = standard_options(c.max_iterations);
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

TEST_P(JointLimitsTest, KeepsEveryIterateWithinJointLimits) {
  const BoundedCase& c = GetParam();
  const Robot robot = limited_ur5();
  ASSERT_EQ(std::string(c.robot), "ur5-limited");
  const auto solver = registry().make(c.backend);
  auto workspace = solver->make_workspace(robot);
  const RunOptions options = standard_options(c.max_iterations);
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

TEST_P(GoalsTest, ReachesRandomGoalsOfItsKindJudgedByTheGoalsOwnTest) {
  const GoalCase& c = GetParam();
  const Robot robot = builtin_robot(c.robot);
  const Solver solver = make_solver(c.backend);
  auto workspace = solver.make_workspace(robot);
  SolverOptions options;
  options.tol_rot = 1e-5;
  options.tol_pos = 0.01;
  options.max_iterations = c.max_iterations;
  options.max_restarts = 20;
  const PoseTolerance tolerance{options.tol_rot, *options.tol_pos};
  std::mt19937_64 rng(20240611);
  int successes = 0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Matrix4d pose = forward_kinematics(robot, test::random_configuration(robot, rng));
    const Goal goal = reachable_goal(c.goal, robot, pose, k, rng);
    const Objective objective(robot, goal);
    SolveResult result;
    solver.solve(objective, robot.nominal_configuration(), options, *workspace, result);
    const bool reached = verify(robot, goal, result.q, tolerance).reached();
    EXPECT_EQ(result.converged(), reached) << result.brief_report();
    if (goal.uses_log_error()) {
      EXPECT_EQ(reached, meets_components(robot, goal, result.q, tolerance)) << k;
    }
    successes += reached ? 1 : 0;
  }
  EXPECT_GE(successes, c.min_successes);
}

TEST_P(UnsupportedGoalTest, IsInvalidInputNamingBackendAndGoal) {
  const UnsupportedGoalCase& c = GetParam();
  const Robot robot = builtin_robot("ur5");
  std::mt19937_64 rng(3);
  const Goal goal = reachable_goal(
      c.goal, robot, forward_kinematics(robot, robot.nominal_configuration()), 0, rng);
  const SolveResult result = registry().make(c.backend)->solve(
      Objective(robot, goal), robot.nominal_configuration(), standard_options(100));
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  EXPECT_NE(result.message.find(c.backend), std::string::npos) << result.message;
  EXPECT_NE(result.message.find(std::string("'") + to_string(c.goal) + "' goal"), std::string::npos)
      << result.message;
  // A chain with it reports the same, never a success of another goal.
  const SolveResult chained = make_solver(std::string(c.backend))
                                  .solve(Objective(robot, goal), robot.nominal_configuration());
  EXPECT_FALSE(chained.converged());
}

// An executable instantiates the suites its backends pass; a lean build may have no case for some.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BackendTest);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(IterationTracingBackendTest);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PaperGoalsTest);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RandomTargetsTest);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(JointLimitsTest);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GoalsTest);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(UnsupportedGoalTest);

}  // namespace

const BackendRegistry& registry() { return BackendRegistry::global(); }

void PrintTo(const BackendCase& c, std::ostream* out) { *out << c.backend; }
void PrintTo(const BoundedCase& c, std::ostream* out) { *out << c.backend << " on " << c.robot; }
void PrintTo(const GoalCase& c, std::ostream* out) {
  *out << c.backend << "/" << to_string(c.goal) << "/" << c.robot;
}

void PrintTo(const UnsupportedGoalCase& c, std::ostream* out) {
  *out << c.backend << "/" << to_string(c.goal);
}

}  // namespace screwik::conformance
