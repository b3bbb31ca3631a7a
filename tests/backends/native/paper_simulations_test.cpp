// The paper's simulations (Section 4) as specifications, with the data of
// tests/data/paper_robots.json, a copy of the paper's tables (Tables 1–4). Every result is
// checked by screwik's own forward kinematics, never by a backend's claim.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "screwik/backends.hpp"
#include "screwik/backends/native.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/paper_reference.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

struct Outcome {
  SolveResult result;
  PoseError error;  // recomputed from the returned Θ
};

Outcome solve(const std::string& backend, const Robot& robot, const Eigen::Matrix4d& target,
              const Eigen::VectorXd& seed, const RunOptions& options) {
  const Objective objective(robot, target);
  Outcome run{make_backend(backend)->solve(objective, seed, options), {}};
  run.error = pose_error(forward_kinematics(robot, run.result.q), target);
  return run;
}

bool reached(const Outcome& run, const RunOptions& options, const Robot& robot) {
  return run.error.rotation <= options.tol_rot &&
         run.error.position <= options.position_tolerance(robot) &&
         robot.within_limits(run.result.q);
}

TEST(SimulationI, NiccdConvergesFromBothPaperStartsOnScaraAndUr5) {
  for (const std::string name : {"scara", "ur5"}) {
    const Robot robot = builtin_robot(name);
    const test::PaperRobot& paper = test::paper_robot(name);
    for (const std::string start : {"in1", "in2"}) {
      const RunOptions options;  // tolerances 1e-9 and 1e-9·L, 100 iterations
      const Outcome run =
          solve("niccd", robot, paper.T_goal_computed, paper.theta_in.at(start), options);
      EXPECT_TRUE(reached(run, options, robot))
          << name << " from " << start << ": " << run.result.brief_report();
      EXPECT_TRUE(run.result.converged());
      std::printf("[ sim I ] %s from %s: niccd %s\n", name.c_str(), start.c_str(),
                  run.result.brief_report().c_str());
    }
  }
}

TEST(SimulationI, NewtonRaphsonConvergesFromIn1AndFailsFromIn2OnScara) {
  // The measured baseline of Modern Robotics' IKinSpace: SCARA from Θ_in1 in 26 iterations, and no
  // convergence from Θ_in2, as the paper's Figure 2 shows.
  const Robot robot = builtin_robot("scara");
  const test::PaperRobot& paper = test::paper_robot("scara");
  const RunOptions options;
  const Outcome in1 = solve("nr", robot, paper.T_goal_computed, paper.theta_in.at("in1"), options);
  EXPECT_TRUE(reached(in1, options, robot)) << in1.result.brief_report();
  EXPECT_EQ(in1.result.iterations, 26);
  const Outcome in2 = solve("nr", robot, paper.T_goal_computed, paper.theta_in.at("in2"), options);
  EXPECT_FALSE(reached(in2, options, robot)) << in2.result.brief_report();
  EXPECT_GT(in2.error.position, 1.0);  // it ends far away, not merely short of the tolerance
  // UR5 is recorded, not asserted: NR's path from these starts wanders for dozens of iterations
  // and is sensitive to the last bits of FK (see the closing notes).
  for (const std::string start : {"in1", "in2"}) {
    const Outcome ur5 = solve("nr", builtin_robot("ur5"), test::paper_robot("ur5").T_goal_computed,
                              test::paper_robot("ur5").theta_in.at(start), options);
    std::printf("[ sim I ] ur5 from %s: nr %s\n", start.c_str(), ur5.result.brief_report().c_str());
  }
}

TEST(SimulationII, NiccdReachesRoundingLevelErrorsOnStanfordArmAndWam7r) {
  // 150 iterations with the convergence test off (tolerances 0). Paper: 1e-13 mm and 1e-15;
  // double-precision FK alone rounds at 2–6e-13 mm here.
  for (const std::string name : {"stanford", "wam7r"}) {
    const Robot robot = builtin_robot(name);
    const test::PaperRobot& paper = test::paper_robot(name);
    RunOptions options;
    options.tol_rot = 0.0;
    options.tol_pos = 0.0;
    options.max_iterations = 150;
    const Outcome run =
        solve("niccd", robot, paper.T_goal_computed, paper.theta_in.at("in"), options);
    EXPECT_EQ(run.result.status, SolveStatus::kIterationLimit);
    EXPECT_EQ(run.result.iterations, 150);
    EXPECT_LE(run.error.position, 1e-11) << name;
    EXPECT_LE(run.error.rotation, 1e-13) << name;
    std::printf("[ sim II ] %s: niccd Err_R %.3g, Err_P %.3g mm\n", name.c_str(),
                run.error.rotation, run.error.position);
  }
}

TEST(SimulationV, IccdBeatsCcdTenfoldAndNiccdTakesIccdThenNewtonSteps) {
  const Robot robot = builtin_robot("ur5");
  const test::PaperRobot& paper = test::paper_robot("ur5");
  const Eigen::VectorXd& seed = paper.theta_in.at("in2");
  RunOptions traced;
  traced.record_trace = true;
  traced.tol_rot = 0.0;
  traced.tol_pos = 0.0;

  traced.max_iterations = 2;
  const Outcome iccd = solve("iccd", robot, paper.T_goal_computed, seed, traced);
  ASSERT_EQ(iccd.result.trace.size(), 3u);
  const double iccd_err_p = iccd.result.trace[2].err_pos;

  traced.max_iterations = 1000;
  const Outcome ccd = solve("ccd", robot, paper.T_goal_computed, seed, traced);
  int ccd_iterations = -1;
  for (const TraceEntry& entry : ccd.result.trace) {
    if (entry.err_pos <= iccd_err_p) {
      ccd_iterations = entry.iteration;
      break;
    }
  }
  ASSERT_GT(ccd_iterations, 0) << "CCD never reached ICCD's 2-iteration Err_P";
  EXPECT_GE(ccd_iterations, 10 * 2);  // paper: 29 iterations against 2

  RunOptions options;
  options.record_trace = true;
  const Outcome niccd = solve("niccd", robot, paper.T_goal_computed, seed, options);
  ASSERT_TRUE(reached(niccd, options, robot)) << niccd.result.brief_report();
  EXPECT_LE(niccd.result.iterations, 10);
  const std::vector<TraceEntry>& trace = niccd.result.trace;
  EXPECT_EQ(trace[1].step, steps::kIccd);        // a feasible point first …
  EXPECT_EQ(trace.back().step, steps::kNewton);  // … then Newton's precision
  std::string steps;
  for (std::size_t k = 1; k < trace.size(); ++k) steps += to_string(trace[k].step)[0];
  std::printf(
      "[ sim V ] ICCD Err_P after 2 iterations %.4f mm (paper 5.8159); CCD needs %d iterations "
      "(paper 29); NICCD %d iterations, steps %s\n",
      iccd_err_p, ccd_iterations, niccd.result.iterations, steps.c_str());
}

// Simulation III: per robot, 500 targets FK(Θ) with Θ random in (−π, π] (revolute) and ±200 mm
// (prismatic), each with its own random seed; success Err_R ≤ 1e-6 and Err_P ≤ 1e-6 mm within 100
// iterations (the protocol of Simulation III).
double success_rate(const std::string& backend, const Robot& robot, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto solver = make_backend(backend);
  auto workspace = solver->make_workspace(robot);
  RunOptions options;
  options.tol_rot = 1e-6;
  options.tol_pos = 1e-6;
  options.max_iterations = 100;
  SolveResult result;
  Workspace ws(robot);
  int successes = 0;
  constexpr int kTargets = 500;
  for (int k = 0; k < kTargets; ++k) {
    const Eigen::VectorXd goal = test::random_configuration(robot, rng);
    const Eigen::VectorXd start = test::random_configuration(robot, rng);
    const Eigen::Matrix4d target = forward_kinematics(robot, goal);
    solver->solve(Objective(robot, target), start, options, *workspace, result);
    const PoseError error = pose_error(forward_kinematics(robot, result.q, ws), target);
    successes += error.rotation <= 1e-6 && error.position <= 1e-6 && robot.within_limits(result.q);
  }
  return static_cast<double>(successes) / kTargets;
}

TEST(SimulationIII, NiccdSucceedsAtLeastAsOftenAsNewtonRaphsonOnEveryRobot) {
  struct Expectation {
    const char* robot;
    double niccd_at_least;  // paper: ≈100, 100, 100, 94.5, 93.1 %
  };
  for (const Expectation& e :
       {Expectation{"3p", 0.99}, Expectation{"3r", 0.99}, Expectation{"scara", 0.99},
        Expectation{"ur5", 0.93}, Expectation{"wam7r", 0.93}}) {
    const Robot robot = builtin_robot(e.robot);
    const double niccd = success_rate("niccd", robot, 2024);
    const double nr = success_rate("nr", robot, 2024);
    std::printf("[ sim III ] %-6s niccd %5.1f %%   nr %5.1f %%\n", e.robot, 100 * niccd, 100 * nr);
    EXPECT_GE(niccd, e.niccd_at_least) << e.robot;
    EXPECT_GE(niccd, nr) << e.robot;
  }
}

}  // namespace
}  // namespace screwik
