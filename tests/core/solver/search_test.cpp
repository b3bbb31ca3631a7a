// The hooks a planner drives a search with (SearchHooks): accept, cost, on_solution, the stop
// token, and SolverOptions::consistency_limits, against independent truth (Hawkins' closed form
// for UR5) and screwik's FK of every returned solution. Every search here is bounded by a restart
// count, never by the clock, and no test waits on time.
#include "screwik/search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <span>
#include <stdexcept>
#include <stop_token>
#include <thread>
#include <vector>

#include "screwik/backend_support.hpp"
#include "screwik/batch.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/registry.hpp"
#include "screwik/solver.hpp"
#include "screwik/trajectory.hpp"
#include "support/random_robots.hpp"
#include "support/solve_checks.hpp"
#include "support/ur_analytic_ik.hpp"

namespace screwik {
namespace {

constexpr double kFree = std::numeric_limits<double>::infinity();  // a consistency limit

using test::search_options;

double pose_gap(const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Matrix4d& target) {
  const PoseError error = pose_error(forward_kinematics(robot, q), target);
  return std::max(error.rotation, error.position / robot.length_scale());
}

bool contains(const std::vector<Eigen::VectorXd>& set, const Robot& robot,
              const Eigen::Ref<const Eigen::VectorXd>& q, double distance) {
  return std::any_of(set.begin(), set.end(), [&](const Eigen::VectorXd& member) {
    return solution_distance(robot, member, q) < distance;
  });
}

// The planner's test of the issue: the elbow (joint 3) bent one way only, whatever turn its value
// is given in.
bool elbow_down(const Eigen::Ref<const Eigen::VectorXd>& q) { return wrap_angle(q[2]) <= 0.0; }

// A run that never converges: one counted iteration per step, until the limit or a stop.
class CountingBackend final : public Backend {
 public:
  CountingBackend() : Backend(BackendInfo{"counting", "counts its iterations, never converges"}) {}

  // Every iteration of every run, for another thread to watch.
  mutable std::atomic<long> iterations{0};
  // The seed of every run (read only once the solves are done).
  mutable std::vector<Eigen::VectorXd> seeds;

 protected:
  std::unique_ptr<BackendWorkspace> create_workspace(const Robot& robot) const override {
    return std::make_unique<BackendWorkspace>(robot);
  }

  RunEnd run(const Objective&, const Eigen::VectorXd& seed, const RunOptions& options,
             BackendWorkspace&, SolveMonitor& monitor, Eigen::VectorXd& q) const override {
    seeds.push_back(seed);
    q = seed;
    int done = 0;
    while (done < options.max_iterations) {
      if (monitor.stop_requested()) return {SolveStatus::kStopped, done, ""};
      ++done;
      iterations.fetch_add(1);
    }
    return {SolveStatus::kIterationLimit, done, ""};
  }
};

// UR5 (±2π limits) with its closed form, and lm with a workspace.
class Ur5Search : public ::testing::Test {
 protected:
  Eigen::Matrix4d random_target() {
    return forward_kinematics(robot, test::random_configuration(robot, rng));
  }

  const test::UrGeometry geometry = test::ur5_geometry();
  const Robot robot = test::ur_robot(geometry);
  const Solver solver = make_solver("lm");
  std::unique_ptr<Solver::Workspace> ws = solver.make_workspace(robot);
  std::mt19937_64 rng{41};
};

TEST_F(Ur5Search, AcceptKeepsExactlyTheAcceptedClosedFormBranches) {
  SearchHooks hooks;
  hooks.accept = elbow_down;
  const int poses = 40;
  int complete = 0, tested = 0;
  SolveResult result;
  for (int k = 0; k < poses; ++k) {
    const Eigen::Matrix4d target = random_target();
    std::vector<Eigen::VectorXd> accepted;
    for (const Eigen::VectorXd& q : test::ur_inverse(geometry, target)) {
      if (elbow_down(q)) accepted.push_back(q);
    }
    if (accepted.empty()) continue;
    ++tested;
    solver.solve_all(Objective(robot, target), robot.nominal_configuration(),
                     search_options(Selection::kFirst, 200), hooks, *ws, result);
    ASSERT_TRUE(result.converged()) << result.brief_report();
    EXPECT_TRUE(elbow_down(result.q));
    const std::span<const Solution> found = ws->found_solutions();
    bool spurious = false;
    for (const Solution& solution : found) {
      EXPECT_TRUE(elbow_down(solution.q)) << solution.q.transpose();
      EXPECT_LT(pose_gap(robot, solution.q, target), 1e-8);
      spurious = spurious || !contains(accepted, robot, solution.q, 1e-5);
    }
    EXPECT_FALSE(spurious) << "target " << k;
    EXPECT_GT(result.rejected_by_accept, 0) << "the refused branches were met too";
    complete += !spurious && found.size() == accepted.size();
  }
  EXPECT_GE(tested, poses / 2);
  EXPECT_GE(complete, tested - 1) << "of " << tested;
}

TEST_F(Ur5Search, EverythingRefusedIsRejectedWithTheRefusalsCounted) {
  int calls = 0;
  SearchHooks hooks;
  hooks.accept = [&](const Eigen::Ref<const Eigen::VectorXd>&) {
    ++calls;
    return false;
  };
  const Eigen::Matrix4d target = random_target();
  SolveResult result;
  solver.solve(Objective(robot, target), robot.nominal_configuration(),
               search_options(Selection::kFirst, 20), hooks, *ws, result);
  EXPECT_EQ(result.status, SolveStatus::kRejected) << result.brief_report();
  EXPECT_STREQ(to_string(result.status), "rejected");
  EXPECT_GT(calls, 0);
  EXPECT_EQ(result.rejected_by_accept, calls);
  EXPECT_EQ(result.rejected_by_limits, 0);
  EXPECT_EQ(result.solutions_seen, 0);
  EXPECT_EQ(result.restarts, 20) << "every refusal goes on from a new seed";

  // Limits of 0.1 around a seed 0.3 from the generating configuration: the solution the restarts
  // converge to is refused by the limits, before accept.
  calls = 0;
  const Eigen::VectorXd theta = test::random_configuration(robot, rng);
  const Eigen::VectorXd seed = theta + Eigen::VectorXd::Constant(6, 0.3);
  SolverOptions limited = search_options(Selection::kClosest, 20);
  limited.consistency_limits = Eigen::VectorXd::Constant(6, 0.1);
  solver.solve(Objective(robot, forward_kinematics(robot, theta)), seed, limited, hooks, *ws,
               result);
  EXPECT_EQ(result.status, SolveStatus::kRejected) << result.brief_report();
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(result.rejected_by_accept, 0);
  EXPECT_GT(result.rejected_by_limits, 0);
  EXPECT_TRUE(ws->found_solutions().empty());
}

TEST_F(Ur5Search, CostPicksTheClosedFormBranchOfLeastCost) {
  // Periodic in every joint, so that the turn a solution comes in does not matter.
  const Eigen::VectorXd centre = (Eigen::VectorXd(6) << 0.3, -1.0, 0.8, 0.2, -0.5, 1.1).finished();
  const auto cost = [&](const Eigen::Ref<const Eigen::VectorXd>& q) {
    return (1.0 - (q - centre).array().cos()).sum();
  };
  SearchHooks hooks;
  hooks.cost = cost;
  for (int k = 0; k < 10; ++k) {
    const Eigen::Matrix4d target = random_target();
    const std::vector<Eigen::VectorXd> truth = test::ur_inverse(geometry, target);
    ASSERT_FALSE(truth.empty());
    const auto best = std::min_element(
        truth.begin(), truth.end(),
        [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return cost(a) < cost(b); });
    SolveResult result;
    solver.solve(Objective(robot, target), robot.nominal_configuration(),
                 search_options(Selection::kClosest, 300), hooks, *ws, result);
    ASSERT_TRUE(result.converged()) << result.brief_report();
    EXPECT_EQ(result.selected_by, Selection::kCustom);
    EXPECT_STREQ(to_string(result.selected_by), "custom");
    EXPECT_LT(solution_distance(robot, result.q, *best), 1e-5)
        << "target " << k << ": " << result.q.transpose();
  }
}

TEST_F(Ur5Search, OnSolutionSeesEachDistinctAcceptedSolutionInOrderAndCanEndTheSearch) {
  const Eigen::Matrix4d target = random_target();
  std::vector<Eigen::VectorXd> seen;
  SearchHooks hooks;
  hooks.accept = elbow_down;
  hooks.on_solution = [&](const Solution& solution) {
    seen.push_back(solution.q);
    return true;
  };
  SolveResult result;
  solver.solve_all(Objective(robot, target), robot.nominal_configuration(),
                   search_options(Selection::kFirst, 200), hooks, *ws, result);
  ASSERT_TRUE(result.converged()) << result.brief_report();
  const std::span<const Solution> found = ws->found_solutions();
  ASSERT_EQ(seen.size(), found.size());
  ASSERT_GE(seen.size(), 2u) << "the test needs two solutions";
  for (std::size_t a = 0; a < seen.size(); ++a) {
    EXPECT_EQ(seen[a], found[a].q) << "in the order found";
    EXPECT_TRUE(elbow_down(seen[a]));
    EXPECT_LT(pose_gap(robot, seen[a], target), 1e-8);
    for (std::size_t b = 0; b < a; ++b) {
      EXPECT_GE(solution_distance(robot, seen[a], seen[b]), kSameSolutionDistance);
    }
  }

  // Returning false at the second solution ends the search there, with the best so far.
  std::vector<Eigen::VectorXd> first_two;
  hooks.on_solution = [&](const Solution& solution) {
    first_two.push_back(solution.q);
    return first_two.size() < 2;
  };
  solver.solve_all(Objective(robot, target), robot.nominal_configuration(),
                   search_options(Selection::kFirst, 200), hooks, *ws, result);
  EXPECT_EQ(result.status, SolveStatus::kConverged) << result.brief_report();
  ASSERT_EQ(first_two.size(), 2u);
  EXPECT_EQ(first_two[0], seen[0]);
  EXPECT_EQ(first_two[1], seen[1]);
  EXPECT_EQ(result.solutions_seen, 2);
  EXPECT_LT(result.restarts, 200);
  EXPECT_EQ(result.q, seen[0]) << "first: the first solution is the best";
}

TEST_F(Ur5Search, ConsistencyLimitsHoldOnTenThousandSolves) {
  const Eigen::VectorXd limits = (Eigen::VectorXd(6) << 0.4, 0.3, 0.5, kFree, 0.6, 0.35).finished();
  SolverOptions options = search_options(Selection::kFirst, 10);
  options.consistency_limits = limits;
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  int converged = 0;
  SolveResult result;
  const int solves = 10000;
  for (int k = 0; k < solves; ++k) {
    const Eigen::VectorXd theta = test::random_configuration(robot, rng);
    Eigen::VectorXd seed = theta;
    for (double& value : seed) value += jitter(rng);
    const Eigen::Matrix4d target = forward_kinematics(robot, theta);
    solver.solve(Objective(robot, target), seed, options, *ws, result);
    if (!result.converged()) {
      EXPECT_NE(result.status, SolveStatus::kInvalidInput) << result.message;
      continue;
    }
    ++converged;
    EXPECT_LT(pose_gap(robot, result.q, target), 1e-8);
    for (int j = 0; j < 6; ++j) {
      ASSERT_LE(std::abs(result.q[j] - seed[j]), limits[j])
          << "solve " << k << ", joint " << j + 1 << ": " << result.q.transpose() << " from "
          << seed.transpose();
    }
  }
  // The generating configuration is within the limits of every seed: nearly all converge.
  EXPECT_GT(converged, solves * 95 / 100);
}

TEST_F(Ur5Search, RestartSeedsAreDrawnWithinTheConsistencyLimits) {
  const auto counting = std::make_shared<CountingBackend>();
  const Solver counting_solver({counting});
  auto counting_ws = counting_solver.make_workspace(robot);
  SolverOptions options = search_options(Selection::kFirst, 50);
  options.max_iterations = 1;
  options.consistency_limits = Eigen::VectorXd::Constant(6, 0.2);
  const Eigen::VectorXd seed = (Eigen::VectorXd(6) << 0.5, -1.0, 2.0, 6.2, -6.2, 0.0).finished();
  SolveResult result;
  counting_solver.solve(Objective(robot, random_target()), seed, options, *counting_ws, result);
  EXPECT_EQ(result.restarts, 50);
  ASSERT_EQ(counting->seeds.size(), 51u);
  for (const Eigen::VectorXd& drawn : counting->seeds) {
    EXPECT_LE((drawn - seed).cwiseAbs().maxCoeff(), 0.2 + 1e-12) << drawn.transpose();
    EXPECT_TRUE(robot.within_limits(drawn)) << "and within the joint limits (±2π)";
  }
}

TEST_F(Ur5Search, HooksThatAcceptEverythingChangeNothingWhenTheRestartBoundBinds) {
  SearchHooks hooks;
  hooks.accept = [](const Eigen::Ref<const Eigen::VectorXd>&) { return true; };
  hooks.on_solution = [](const Solution&) { return true; };
  std::stop_source never;
  const auto stoppable = [&](Selection select) {
    SolverOptions options = search_options(select, 60);
    options.stop = never.get_token();
    return options;
  };
  auto other_ws = solver.make_workspace(robot);
  for (int k = 0; k < 5; ++k) {
    const Objective objective(robot, random_target());
    const Eigen::VectorXd seed = test::random_configuration(robot, rng);
    for (const Selection select : {Selection::kFirst, Selection::kClosest}) {
      SolveResult plain, hooked;
      solver.solve(objective, seed, search_options(select, 60), *ws, plain);
      solver.solve(objective, seed, stoppable(select), hooks, *other_ws, hooked);
      EXPECT_EQ(plain.status, hooked.status);
      EXPECT_EQ(plain.q, hooked.q) << to_string(select);
      EXPECT_EQ(plain.iterations, hooked.iterations);
      EXPECT_EQ(plain.restart, hooked.restart);
      EXPECT_EQ(plain.restarts, hooked.restarts);
      EXPECT_EQ(plain.solutions_seen, hooked.solutions_seen);
    }
    SolveResult plain, hooked;
    solver.solve_all(objective, seed, search_options(Selection::kFirst, 60), *ws, plain);
    solver.solve_all(objective, seed, stoppable(Selection::kFirst), hooks, *other_ws, hooked);
    ASSERT_EQ(ws->found_solutions().size(), other_ws->found_solutions().size());
    for (std::size_t s = 0; s < ws->found_solutions().size(); ++s) {
      EXPECT_EQ(ws->found_solutions()[s].q, other_ws->found_solutions()[s].q);
    }
  }
}

TEST_F(Ur5Search, AnExceptionFromAHookReachesTheCallerAndTheWorkspaceStaysUsable) {
  const Objective objective(robot, random_target());
  const Eigen::VectorXd seed = robot.nominal_configuration();
  SearchHooks throwing;
  throwing.accept = [](const Eigen::Ref<const Eigen::VectorXd>&) -> bool {
    throw std::runtime_error("collision checker failed");
  };
  SolveResult result;
  EXPECT_THROW(
      solver.solve(objective, seed, search_options(Selection::kClosest, 30), throwing, *ws, result),
      std::runtime_error);
  SolveResult fresh;
  solver.solve(objective, seed, search_options(Selection::kClosest, 30), *ws, result);
  solver.solve(objective, seed, search_options(Selection::kClosest, 30),
               *solver.make_workspace(robot), fresh);
  EXPECT_TRUE(result.converged());
  EXPECT_EQ(result.q, fresh.q);
  EXPECT_EQ(result.solutions_seen, fresh.solutions_seen);
}

// A posture needs a null space: the 7-joint WAM.
TEST(SearchHooks, PostureStepsArePassedThroughAccept) {
  const Robot robot = builtin_robot("wam7r");
  const Solver solver = make_solver("lm");
  auto ws = solver.make_workspace(robot);
  std::mt19937_64 rng(17);
  const Eigen::Matrix4d target = forward_kinematics(robot, test::random_configuration(robot, rng));
  SolverOptions options = search_options(Selection::kFirst, 20);
  options.posture.kind = PostureKind::kManipulability;
  options.posture.max_steps = 30;
  SolveResult free, held;
  solver.solve(Objective(robot, target), robot.nominal_configuration(), options, *ws, free);
  ASSERT_TRUE(free.converged());
  ASSERT_GT(free.posture_steps, 0) << "the test needs a posture that moves";
  // Only the search's own solution is accepted: no posture step can be kept.
  int calls = 0;
  SearchHooks hooks;
  hooks.accept = [&](const Eigen::Ref<const Eigen::VectorXd>&) { return ++calls == 1; };
  solver.solve(Objective(robot, target), robot.nominal_configuration(), options, hooks, *ws, held);
  EXPECT_TRUE(held.converged());
  EXPECT_EQ(held.posture_steps, 0);
  EXPECT_GT(held.rejected_by_accept, 0);
  EXPECT_LT(pose_gap(robot, held.q, target), 1e-8);
}

TEST_F(Ur5Search, AStopRequestedBeforeTheSolveEndsItAtOnce) {
  std::stop_source source;
  source.request_stop();
  SolverOptions options = search_options(Selection::kClosest, 100);
  options.stop = source.get_token();
  SolveResult result;
  solver.solve(Objective(robot, random_target()), robot.nominal_configuration(), options, *ws,
               result);
  EXPECT_EQ(result.status, SolveStatus::kStopped);
  EXPECT_STREQ(to_string(result.status), "stopped");
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(result.restarts, 0);
  EXPECT_EQ(result.q.size(), 6);
}

// The tracker's attempts pass through accept: seeded on the elbow-down branch of a path, a
// tracker that accepts only the elbow-up branch returns that branch at every point it reaches.
TEST_F(Ur5Search, EveryTrackedPointHasPassedAccept) {
  Eigen::VectorXd start(6);
  start << 0.4, -1.2, -1.0, -0.6, 1.1, 0.3;
  std::vector<TimedPose> path;
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = start + 0.01 * k * Eigen::VectorXd::Ones(6);
    path.push_back({0.01 * k, forward_kinematics(robot, q)});
  }
  SearchHooks hooks;
  hooks.accept = [](const Eigen::Ref<const Eigen::VectorXd>& q) { return !elbow_down(q); };
  const Trajectory trajectory = solve_trajectory(
      robot, path, solver, search_options(Selection::kFirst, 100), start, TrackingOptions{}, hooks);
  EXPECT_GT(trajectory.converged, 15);
  for (const TrajectoryPoint& point : trajectory.points) {
    if (point.status != SolveStatus::kConverged) continue;
    EXPECT_FALSE(elbow_down(point.q)) << point.q.transpose();
    EXPECT_LT(pose_gap(robot, point.q, point.target.pose), 1e-8);
  }
}

TEST(SearchStop, AStopFromAnotherThreadEndsTheRunningIterationAndTheSearch) {
  const Robot robot = test::ur_robot(test::ur5_geometry());
  const auto counting = std::make_shared<CountingBackend>();
  const Solver solver({counting});
  auto ws = solver.make_workspace(robot);
  SolverOptions options = search_options(Selection::kClosest, 100);
  options.max_iterations = INT_MAX;  // without the stop the first run would not end
  std::stop_source source;
  options.stop = source.get_token();
  long at_request = 0;
  std::jthread stopper([&] {
    while (counting->iterations.load() < 1000) std::this_thread::yield();
    source.request_stop();
    // Read after the request: an iteration that began before it may still finish after this.
    at_request = counting->iterations.load();
  });
  SolveResult result;
  solver.solve(Objective(robot, forward_kinematics(robot, robot.nominal_configuration())),
               Eigen::VectorXd::Constant(6, 0.5), options, *ws, result);
  stopper.join();
  EXPECT_EQ(result.status, SolveStatus::kStopped) << result.brief_report();
  EXPECT_EQ(result.restarts, 0);
  EXPECT_GE(result.iterations, at_request);
  EXPECT_LE(result.iterations, at_request + 1) << "within one iteration of the request";
}

// lm and niccd at tolerances of 0 run to their iteration limit, never stopping early: with a
// limit of INT_MAX only the stop from the other thread ends the solve.
TEST(SearchStop, AStopFromAnotherThreadEndsANativeRunThatNothingElseWouldEnd) {
  const Robot robot = test::ur_robot(test::ur5_geometry());
  for (const char* chain : {"lm", "niccd"}) {
    const Solver solver = make_solver(chain);
    SolverOptions options = search_options(Selection::kFirst, 100);
    options.tol_rot = 0.0;
    options.tol_pos = 0.0;
    options.max_iterations = INT_MAX;
    std::stop_source source;
    options.stop = source.get_token();
    std::jthread stopper([&] { source.request_stop(); });
    SolveResult result;
    solver.solve(Objective(robot, robot.home()), Eigen::VectorXd::Constant(6, 0.5), options,
                 *solver.make_workspace(robot), result);
    EXPECT_EQ(result.status, SolveStatus::kStopped) << chain << ": " << result.brief_report();
    EXPECT_EQ(result.restarts, 0) << chain;
    // (q is NaN when the stop came before the first run began.)
    EXPECT_EQ(result.q.size(), 6) << chain;
  }
}

TEST(SearchStop, ABatchStopEndsTheSolvesInProgressAndMarksTheRestStopped) {
  const Robot robot = test::ur_robot(test::ur5_geometry());
  const auto counting = std::make_shared<CountingBackend>();
  const Solver solver({counting});
  SolverOptions options = search_options(Selection::kFirst, 0);
  options.max_iterations = INT_MAX;
  std::vector<Target> targets(5);
  for (Target& target : targets) target.pose = robot.home();
  std::stop_source source;
  BatchControl control;
  control.stop = source.get_token();
  std::jthread stopper([&] {
    while (counting->iterations.load() < 1000) std::this_thread::yield();
    source.request_stop();
  });
  BatchSolver batch(solver, robot, 1);
  std::vector<SolveResult> results;
  const BatchSummary summary = batch.solve(targets, options, results, control);
  stopper.join();
  EXPECT_TRUE(summary.stopped);
  EXPECT_EQ(summary.solved, 0u);
  for (const SolveResult& result : results) EXPECT_EQ(result.status, SolveStatus::kStopped);
  EXPECT_EQ(results.back().message, "target 4: not solved: the batch was stopped");
}

TEST(SearchHooks, ABatchPassesAcceptAndTheLimitsToEveryTarget) {
  const test::UrGeometry geometry = test::ur5_geometry();
  const Robot robot = test::ur_robot(geometry);
  const Solver solver = make_solver("lm");
  std::mt19937_64 rng(8);
  std::vector<Target> targets(20);
  for (Target& target : targets) {
    target.pose = forward_kinematics(robot, test::random_configuration(robot, rng));
  }
  SearchHooks hooks;
  hooks.accept = elbow_down;
  const std::vector<SolveResult> results =
      solve_batch(solver, robot, targets, search_options(Selection::kFirst, 50), 2, {}, hooks);
  int converged = 0;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (!results[i].converged()) continue;
    ++converged;
    EXPECT_TRUE(elbow_down(results[i].q)) << i;
    EXPECT_LT(pose_gap(robot, results[i].q, targets[i].pose), 1e-8);
  }
  EXPECT_GT(converged, 10);
}

TEST(SearchHooks, ACustomSelectionWithoutACostIsInvalidInput) {
  const Robot robot = test::ur_robot(test::ur5_geometry());
  SolverOptions options;
  options.select = Selection::kCustom;
  const SolveResult result = make_solver("lm").solve(Objective(robot, robot.home()),
                                                     robot.nominal_configuration(), options);
  EXPECT_EQ(result.status, SolveStatus::kInvalidInput);
  options.select = Selection::kFirst;
  options.consistency_limits = Eigen::VectorXd::Constant(5, 1.0);
  EXPECT_NE(consistency_limits_problem(robot, options.consistency_limits), "");
  EXPECT_EQ(make_solver("lm")
                .solve(Objective(robot, robot.home()), robot.nominal_configuration(), options)
                .status,
            SolveStatus::kInvalidInput);
  options.consistency_limits = Eigen::VectorXd::Constant(6, 1.0);
  options.consistency_limits[2] = -0.1;
  EXPECT_NE(consistency_limits_problem(robot, options.consistency_limits).find("limit 3"),
            std::string::npos);
}

}  // namespace
}  // namespace screwik
