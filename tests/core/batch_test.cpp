// solve_batch: the same results as one solve at a time, for any thread count; invalid targets
// named; progress, stop and errors.
#include "screwik/batch.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/random_targets.hpp"
#include "screwik/registry.hpp"
#include "screwik/verification.hpp"

namespace screwik {
namespace {

// UR5 targets from the nominal seed (about one in ten needs restarts) and some from random seeds.
std::vector<Target> mixed_targets(const Robot& robot, int count) {
  std::vector<Target> targets = random_targets(robot, count, 7, InitialGuess::kNominal);
  const std::vector<Target> seeded = random_targets(robot, count / 2, 8, InitialGuess::kRandom);
  for (Target& target : targets) target.seed.reset();
  targets.insert(targets.end(), seeded.begin(), seeded.end());
  return targets;
}

void expect_identical(const SolveResult& a, const SolveResult& b, std::size_t i) {
  ASSERT_EQ(a.q.size(), b.q.size()) << "target " << i;
  for (Eigen::Index j = 0; j < a.q.size(); ++j) EXPECT_EQ(a.q[j], b.q[j]) << "target " << i;
  EXPECT_EQ(a.status, b.status) << "target " << i;
  EXPECT_EQ(a.err_rot, b.err_rot) << "target " << i;
  EXPECT_EQ(a.err_pos, b.err_pos) << "target " << i;
  EXPECT_EQ(a.iterations, b.iterations) << "target " << i;
  EXPECT_EQ(a.restart, b.restart) << "target " << i;
  EXPECT_EQ(a.restarts, b.restarts) << "target " << i;
  EXPECT_EQ(a.backend, b.backend) << "target " << i;
}

TEST(Batch, EqualsOneSolveAtATimeForAnyThreadCount) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  const std::vector<Target> targets = mixed_targets(robot, 120);
  SolverOptions options;  // the restart bound binds: no time budget
  options.max_restarts = 20;
  std::vector<SolveResult> alone;
  int restarted = 0;
  for (const Target& target : targets) {
    alone.push_back(solver.solve(Objective(robot, target.pose),
                                 target.seed ? *target.seed : robot.nominal_configuration(),
                                 options));
    restarted += alone.back().restart > 0;
  }
  EXPECT_GT(restarted, 0) << "no target needed a restart: the test shows less";
  for (const int threads : {1, 2, 3, 8}) {
    const std::vector<SolveResult> batch = solve_batch(solver, robot, targets, options, threads);
    ASSERT_EQ(batch.size(), targets.size());
    for (std::size_t i = 0; i < targets.size(); ++i) expect_identical(batch[i], alone[i], i);
  }
}

// Each target is solved for its goal, not for its pose: a batch of position, axis and bounded
// goals gives what one solve of each gives.
TEST(Batch, SolvesEachTargetsGoal) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  std::vector<Target> targets = random_targets(robot, 30, 9, InitialGuess::kNominal);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    Eigen::Matrix4d turned = targets[i].pose;
    turned.topLeftCorner<3, 3>() *= Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()).matrix();
    Vector6d free_yaw;
    free_yaw << 0, 0, 0, 0, 0, std::numeric_limits<double>::infinity();
    targets[i].goal = i % 3 == 0   ? Goal::position(targets[i].pose.topRightCorner<3, 1>())
                      : i % 3 == 1 ? Goal::met_by(GoalKind::kAxis, targets[i].pose)
                                   : Goal::bounded(turned, free_yaw);
    targets[i].pose = targets[i].goal->pose();
  }
  SolverOptions options;
  options.max_restarts = 20;
  const std::vector<SolveResult> batch = solve_batch(solver, robot, targets, options, 2);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Goal goal = *targets[i].goal;
    const SolveResult alone = solver.solve(Objective(robot, goal), *targets[i].seed, options);
    expect_identical(batch[i], alone, i);
    EXPECT_TRUE(
        verify(robot, goal, batch[i].q, {options.tol_rot, 1e-9 * robot.length_scale()}).reached())
        << "target " << i << " (" << to_string(goal.kind()) << ")";
  }
}

TEST(Batch, ResultsAreVerifiedByForwardKinematics) {
  const Robot robot = builtin_robot("wam7r");
  const Solver solver = make_solver("lm");
  const std::vector<Target> targets = mixed_targets(robot, 40);
  const SolverOptions options;
  const std::vector<SolveResult> results = solve_batch(solver, robot, targets, options, 2);
  const PoseTolerance tolerance{options.tol_rot, 1e-9 * robot.length_scale()};
  for (std::size_t i = 0; i < targets.size(); ++i) {
    ASSERT_TRUE(results[i].converged()) << "target " << i << ": " << results[i].message;
    EXPECT_TRUE(verify(robot, targets[i].pose, results[i].q, tolerance).reached())
        << "target " << i;
  }
}

TEST(Batch, InvalidTargetsAreNamedAndTheOthersSolved) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  std::vector<Target> targets = random_targets(robot, 4, 3, InitialGuess::kNominal);
  targets[1].pose(0, 0) = 2.0;                               // not a rotation
  targets[2].seed = Eigen::VectorXd::Zero(robot.dof() + 1);  // wrong length
  targets[3].pose(1, 3) = std::numeric_limits<double>::quiet_NaN();
  const std::vector<SolveResult> results = solve_batch(solver, robot, targets, {}, 2);
  EXPECT_TRUE(results[0].converged());
  for (std::size_t i = 1; i < 4; ++i) {
    EXPECT_EQ(results[i].status, SolveStatus::kInvalidInput) << i;
    EXPECT_EQ(results[i].message.rfind("target " + std::to_string(i) + ": ", 0), 0u)
        << results[i].message;
  }
  EXPECT_NE(results[1].message.find("SO(3)"), std::string::npos) << results[1].message;
  EXPECT_NE(results[2].message.find("seed"), std::string::npos) << results[2].message;
  EXPECT_NE(results[3].message.find("NaN"), std::string::npos) << results[3].message;
}

TEST(Batch, ProgressCountsEveryTargetOnceInOrder) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  const std::vector<Target> targets = mixed_targets(robot, 30);
  std::vector<std::size_t> seen;
  BatchControl control;
  control.progress = [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, targets.size());
    seen.push_back(done);
  };
  solve_batch(solver, robot, targets, {}, 2, control);
  ASSERT_EQ(seen.size(), targets.size());
  for (std::size_t k = 0; k < seen.size(); ++k) EXPECT_EQ(seen[k], k + 1);
}

TEST(Batch, AStopLeavesTheRemainingTargetsUnsolvedAndSaysSo) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  const std::vector<Target> targets = mixed_targets(robot, 200);
  std::stop_source stop;
  BatchControl control;
  control.stop = stop.get_token();
  control.progress = [&](std::size_t done, std::size_t) {
    if (done == 10) stop.request_stop();
  };
  BatchSolver batch(solver, robot, 2);
  std::vector<SolveResult> results;
  const BatchSummary summary = batch.solve(targets, {}, results, control);
  EXPECT_TRUE(summary.stopped);
  EXPECT_GE(summary.solved, 10u);
  EXPECT_LE(summary.solved, 12u);  // at most one target in flight per thread
  // Never started ("not solved"), or ended by the stop while in flight: status stopped.
  std::size_t unsolved = 0;
  for (const SolveResult& result : results) {
    if (result.message.find("not solved: the batch was stopped") != std::string::npos) {
      EXPECT_EQ(result.status, SolveStatus::kStopped);
      EXPECT_TRUE(result.q.hasNaN());
    }
    unsolved += result.status == SolveStatus::kStopped;
  }
  EXPECT_EQ(unsolved, targets.size() - summary.solved);
}

TEST(Batch, AnExceptionFromTheProgressStopsTheBatchAndIsRethrown) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  const std::vector<Target> targets = mixed_targets(robot, 50);
  std::size_t calls = 0;
  BatchControl control;
  control.progress = [&](std::size_t done, std::size_t) {
    ++calls;
    if (done == 3) throw std::runtime_error("progress failed");
  };
  EXPECT_THROW(solve_batch(solver, robot, targets, {}, 2, control), std::runtime_error);
  EXPECT_EQ(calls, 3u);
}

TEST(Batch, NeedsAThread) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  EXPECT_THROW(BatchSolver(solver, robot, 0), InputError);
}

TEST(Batch, AnEmptyBatchIsNoWork) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver("lm");
  const BatchSummary summary = [&] {
    BatchSolver batch(solver, robot, 2);
    std::vector<SolveResult> results(3);
    const BatchSummary s = batch.solve({}, {}, results);
    EXPECT_TRUE(results.empty());
    return s;
  }();
  EXPECT_EQ(summary.solved, 0u);
  EXPECT_FALSE(summary.stopped);
}

}  // namespace
}  // namespace screwik
