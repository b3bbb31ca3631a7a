// run_comparison, summarize and time_statistics: success by screwik's FK whatever the solver
// claims, the failure names, the order of the progress reports, and the statistics by hand.
#include "screwik/comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/oracle_backend.hpp"

namespace screwik {
namespace {

struct Fixture {
  Robot robot = builtin_robot("3r");
  std::vector<Eigen::VectorXd> goals;
  std::vector<Target> targets;

  Fixture() {
    for (int k = 0; k < 3; ++k) {
      Eigen::VectorXd q(3);
      q << 0.2 * k, -0.3, 0.1 * k;
      goals.push_back(q);
      targets.push_back({forward_kinematics(robot, q), robot.nominal_configuration()});
    }
    Eigen::Matrix4d far = Eigen::Matrix4d::Identity();
    far(0, 3) = 5000.0;  // beyond the arm's 1200 mm reach
    targets.push_back({far, robot.nominal_configuration()});
  }
};

SolverOptions loose_solver_options() {
  SolverOptions options;
  options.tol_rot = 1e-2;
  options.tol_pos = 1.0;
  options.max_restarts = 0;
  return options;
}

TEST(Comparison, SuccessIsDecidedByFkNotByTheSolver) {
  const Fixture f;
  auto exact = std::make_shared<test::OracleBackend>("exact", f.goals);
  // 1e-4 rad off on the first joint: converged for the solver's loose tolerances, not for the
  // comparison's.
  auto sloppy = std::make_shared<test::OracleBackend>("sloppy", f.goals, 1e-4);
  const std::vector<Solver> solvers = {Solver({exact}), Solver({sloppy})};
  // At each report: (done, total) and how many runs each solver has made by then.
  std::vector<std::pair<std::size_t, std::size_t>> reports, runs_made;
  const std::vector<BackendRun> runs =
      run_comparison(f.robot, f.targets, solvers, loose_solver_options(), {1e-9, 1e-6},
                     [&](std::size_t done, std::size_t total) {
                       reports.emplace_back(done, total);
                       runs_made.emplace_back(exact->seeds.size(), sloppy->seeds.size());
                     });

  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].name, "exact");
  EXPECT_EQ(runs[1].name, "sloppy");
  for (const BackendRun& run : runs) ASSERT_EQ(run.outcomes.size(), 4u);
  for (std::size_t t = 0; t < 3; ++t) {
    EXPECT_TRUE(runs[0].outcomes[t].success) << t;
    EXPECT_EQ(runs[0].outcomes[t].failure, "");
    EXPECT_FALSE(runs[1].outcomes[t].success) << t;
    EXPECT_EQ(runs[1].outcomes[t].failure, "rejected_by_fk");
  }
  for (const BackendRun& run : runs) {
    EXPECT_FALSE(run.outcomes[3].success);
    EXPECT_EQ(run.outcomes[3].failure, "local_minimum");
    for (const TargetOutcome& outcome : run.outcomes) {
      EXPECT_EQ(outcome.iterations, 1);
      EXPECT_EQ(outcome.restarts, 0);
      EXPECT_GE(outcome.time_us, 0.0);
    }
  }
  const std::vector<std::pair<std::size_t, std::size_t>> expected_reports = {
      {1, 4}, {2, 4}, {3, 4}, {4, 4}};
  EXPECT_EQ(reports, expected_reports);
  // Interleaved: each target goes through both solvers before the next one starts.
  const std::vector<std::pair<std::size_t, std::size_t>> expected_runs = {
      {1, 1}, {2, 2}, {3, 3}, {4, 4}};
  EXPECT_EQ(runs_made, expected_runs);

  const BackendSummary summary = summarize(runs[0]);
  EXPECT_EQ(summary.name, "exact");
  EXPECT_EQ(summary.targets, 4);
  EXPECT_EQ(summary.successes, 3);
  EXPECT_DOUBLE_EQ(summary.success_rate, 0.75);
  EXPECT_DOUBLE_EQ(summary.mean_iterations, 1.0);
  EXPECT_DOUBLE_EQ(summary.mean_restarts, 0.0);
  EXPECT_EQ(summary.failures, (std::map<std::string, int>{{"local_minimum", 1}}));
  // The oracle returns each goal's q: its distance to the nominal seed, over the 3 successes.
  double distance = 0.0;
  for (const Eigen::VectorXd& q : f.goals) {
    distance += (q - f.robot.nominal_configuration()).norm();
  }
  EXPECT_NEAR(summary.mean_distance_to_seed, distance / 3.0, 1e-12);
  EXPECT_TRUE(std::isnan(runs[0].outcomes[3].distance_to_seed));
  EXPECT_EQ(summarize(runs[1]).failures,
            (std::map<std::string, int>{{"local_minimum", 1}, {"rejected_by_fk", 3}}));
}

TEST(Comparison, TargetWithoutSeedIsAnInputError) {
  const Fixture f;
  std::vector<Target> targets = f.targets;
  targets[2].seed.reset();
  const Solver solver({std::make_shared<test::OracleBackend>("exact", f.goals)});
  try {
    run_comparison(f.robot, targets, {solver}, loose_solver_options(), {1e-9, 1e-6});
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("target 3"), std::string::npos) << e.what();
  }
}

TEST(Comparison, TimeStatisticsByHand) {
  const TimeStatistics odd = time_statistics({4.0, 1.0, 3.0, 2.0, 10.0});
  EXPECT_DOUBLE_EQ(odd.mean, 4.0);
  EXPECT_DOUBLE_EQ(odd.median, 3.0);
  EXPECT_DOUBLE_EQ(odd.p95, 10.0);  // nearest rank ⌈0.95·5⌉ = 5
  EXPECT_DOUBLE_EQ(odd.max, 10.0);
  const TimeStatistics even = time_statistics({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(even.median, 2.5);
  EXPECT_DOUBLE_EQ(even.p95, 4.0);
  std::vector<double> twenty;
  for (int k = 1; k <= 20; ++k) twenty.push_back(k);
  EXPECT_DOUBLE_EQ(time_statistics(twenty).p95, 19.0);  // ⌈0.95·20⌉ = 19
  EXPECT_DOUBLE_EQ(time_statistics({7.0}).p95, 7.0);
}

// The CPU time of the solves the machine disturbed (preempted or faulting) is kept out of the
// undisturbed statistics, and counted.
TEST(Comparison, DisturbedSolvesAreCountedAndLeftOutOfTheUndisturbedCpuTime) {
  BackendRun run;
  run.name = "b";
  for (const auto& [cpu, disturbed] :
       std::vector<std::pair<double, bool>>{{10.0, false}, {900.0, true}, {30.0, false}}) {
    TargetOutcome outcome;
    outcome.success = true;
    outcome.cpu_time_us = outcome.time_us = cpu;
    outcome.disturbed = disturbed;
    run.outcomes.push_back(outcome);
  }
  const BackendSummary summary = summarize(run);
  EXPECT_EQ(summary.disturbed, 1);
  EXPECT_DOUBLE_EQ(summary.cpu_time_us.max, 900.0);
  EXPECT_DOUBLE_EQ(summary.undisturbed_cpu_time_us.max, 30.0);
  EXPECT_DOUBLE_EQ(summary.undisturbed_cpu_time_us.mean, 20.0);
  run.outcomes[0].disturbed = run.outcomes[2].disturbed = true;
  EXPECT_DOUBLE_EQ(summarize(run).undisturbed_cpu_time_us.max, 0.0);
}

}  // namespace
}  // namespace screwik
