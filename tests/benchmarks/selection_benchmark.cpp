// Choosing among solutions (docs/selection.md), measured on the protocols of issue 13:
// - closest against first on the TRAC-IK protocol (UR5, Panda, iiwa 14 from models/urdf/; 1,000
//   targets FK(Θ), Θ uniform within the limits; seed Θ plus a uniform offset of ±0.6 rad per
//   joint clamped to the limits; standard tolerance 1e-5, 1e-5 m; 5 ms budget): the mean joint
//   distance of the answer to the seed, the fraction at least as close as Θ, µs per target;
// - solve_all on UR5 (the DH arm of tests/support/ur_analytic_ik.hpp, ±2π limits) against
//   Hawkins' closed form: the poses on which every analytic solution was found, none spurious,
//   the counts found and analytic as histograms, µs per target;
// - solve_all on 7-joint arms: the distinct self-motion samples found per target;
// - an accept hook (search.hpp) that refuses every UR5 solution with its elbow (joint 3) above 0,
//   about half the branches, against solve_all and the same filter: on 1,000 targets FK(Θ) of
//   models/urdf/ur5.urdf (the arm of the closed form), the success on the targets where an
//   analytic solution has its elbow at or below 0, µs per target.
// One pass over the targets per benchmark (Iterations(1)); compare rows of the same run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "screwik/backends.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/length_unit.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/search.hpp"
#include "screwik/solver.hpp"
#include "screwik/urdf.hpp"
#include "support/random_robots.hpp"
#include "support/ur_analytic_ik.hpp"

namespace screwik {
namespace {

constexpr int kTargets = 1000;

Robot benchmark_robot(const std::string& name) {
  return name == "wam7r" ? builtin_robot(name)
                         : load_robot(std::string(SCREWIK_URDF_DIR) + "/" + name + ".urdf");
}

double microseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
      .count();
}

void TracIkDistance(benchmark::State& state, const std::string& robot_name, Selection select) {
  Robot robot = builtin_robot("ur5");
  try {
    robot = benchmark_robot(robot_name);
  } catch (const std::exception& error) {
    state.SkipWithError(error.what());
    return;
  }
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> offset(-0.6, 0.6);
  std::vector<Eigen::VectorXd> thetas, seeds;
  for (int k = 0; k < kTargets; ++k) {
    thetas.push_back(test::random_configuration(robot, rng));
    Eigen::VectorXd seed = thetas.back();
    for (double& value : seed) value += offset(rng);
    normalize(robot, seed);
    seeds.push_back(seed);
  }
  register_builtin_backends();
  const Solver solver = make_solver("lm");
  const auto ws = solver.make_workspace(robot);
  SolverOptions options;
  options.tol_rot = 1e-5;
  options.tol_pos = 1e-5 / metres_per_unit(robot.length_unit()).value_or(1.0);
  options.time_budget_ms = 5.0;
  options.max_restarts = 1000000;
  options.select = select;
  SolveResult result;
  double distance = 0.0, time_us = 0.0;
  int converged = 0, as_close = 0;
  for (auto _ : state) {
    for (int k = 0; k < kTargets; ++k) {
      const Objective objective(robot, forward_kinematics(robot, thetas[k]));
      const auto start = std::chrono::steady_clock::now();
      solver.solve(objective, seeds[k], options, *ws, result);
      time_us += microseconds_since(start);
      if (!result.converged()) continue;
      ++converged;
      const double d = configuration_distance(robot, result.q, seeds[k]);
      distance += d;
      as_close += d <= configuration_distance(robot, thetas[k], seeds[k]) + 1e-9;
    }
  }
  state.counters["success"] = converged / double(kTargets);
  state.counters["mean_distance"] = distance / std::max(converged, 1);
  state.counters["as_close_as_theta"] = as_close / double(kTargets);
  state.counters["us_per_target"] = time_us / kTargets;
}

// `restarts` 0: the 5 ms budget binds; else that restart bound with no budget.
void SolveAllUr5(benchmark::State& state, int restarts) {
  const test::UrGeometry geometry = test::ur5_geometry();
  const Robot robot = test::ur_robot(geometry);
  register_builtin_backends();
  const Solver solver = make_solver("lm");
  const auto ws = solver.make_workspace(robot);
  SolverOptions options;
  options.time_budget_ms = restarts == 0 ? 5.0 : std::numeric_limits<double>::infinity();
  options.max_restarts = restarts == 0 ? 1000000 : restarts;
  std::mt19937_64 rng(2);
  std::vector<int> found_histogram(17), analytic_histogram(17);
  int complete = 0, spurious = 0, missing = 0;
  double time_us = 0.0;
  SolveResult result;
  for (auto _ : state) {
    for (int k = 0; k < kTargets; ++k) {
      const Eigen::Matrix4d target =
          forward_kinematics(robot, test::random_configuration(robot, rng));
      const std::vector<Eigen::VectorXd> truth = test::ur_inverse(geometry, target);
      const auto start = std::chrono::steady_clock::now();
      solver.solve_all(Objective(robot, target), robot.nominal_configuration(), options, *ws,
                       result);
      time_us += microseconds_since(start);
      const auto found = ws->found_solutions();
      ++found_histogram[std::min<std::size_t>(found.size(), 16)];
      ++analytic_histogram[truth.size()];
      const auto near = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
        return solution_distance(robot, a, b) < 1e-5;
      };
      int target_spurious = 0, target_missing = 0;
      for (const Solution& solution : found) {
        target_spurious += std::none_of(truth.begin(), truth.end(), [&](const Eigen::VectorXd& q) {
          return near(q, solution.q);
        });
      }
      for (const Eigen::VectorXd& q : truth) {
        target_missing += std::none_of(found.begin(), found.end(),
                                       [&](const Solution& s) { return near(q, s.q); });
      }
      spurious += target_spurious;
      missing += target_missing;
      complete += target_spurious == 0 && target_missing == 0;
    }
  }
  state.counters["complete"] = complete / double(kTargets);
  state.counters["missing"] = missing;
  state.counters["spurious"] = spurious;
  state.counters["us_per_target"] = time_us / kTargets;
  for (int n = 0; n <= 16; ++n) {
    if (found_histogram[n] > 0) state.counters["found_" + std::to_string(n)] = found_histogram[n];
    if (analytic_histogram[n] > 0) {
      state.counters["analytic_" + std::to_string(n)] = analytic_histogram[n];
    }
  }
}

void SelfMotion(benchmark::State& state, const std::string& robot_name) {
  Robot robot = builtin_robot("wam7r");
  try {
    robot = benchmark_robot(robot_name);
  } catch (const std::exception& error) {
    state.SkipWithError(error.what());
    return;
  }
  register_builtin_backends();
  const Solver solver = make_solver("lm");
  const auto ws = solver.make_workspace(robot);
  SolverOptions options;
  options.time_budget_ms = 5.0;
  options.max_restarts = 1000000;
  std::mt19937_64 rng(3);
  double samples = 0.0, time_us = 0.0;
  int fewest = std::numeric_limits<int>::max();
  const int targets = 200;
  SolveResult result;
  for (auto _ : state) {
    for (int k = 0; k < targets; ++k) {
      const Objective objective(robot,
                                forward_kinematics(robot, test::random_configuration(robot, rng)));
      const auto start = std::chrono::steady_clock::now();
      solver.solve_all(objective, robot.nominal_configuration(), options, *ws, result);
      time_us += microseconds_since(start);
      samples += ws->solutions_found;
      fewest = std::min(fewest, ws->solutions_found);
    }
  }
  state.counters["mean_samples"] = samples / targets;
  state.counters["fewest_samples"] = fewest;
  state.counters["us_per_target"] = time_us / targets;
}

// The accept hook of a planner that wants the elbow down; the angle is wrapped to (−π, π], as the
// closed form gives it, since the URDF's ±2π limits hold each configuration twice.
bool elbow_down(const Eigen::Ref<const Eigen::VectorXd>& q) { return wrap_angle(q[2]) <= 0.0; }

// `hook`: Solver::solve with the accept hook; else solve_all, then the first solution it accepts.
void AcceptElbowDownUr5(benchmark::State& state, bool hook) {
  Robot robot = builtin_robot("ur5");
  try {
    robot = load_urdf(std::string(SCREWIK_URDF_DIR) + "/ur5.urdf", "base", "tool0");
  } catch (const std::exception& error) {
    state.SkipWithError(error.what());
    return;
  }
  const test::UrGeometry geometry = test::ur5_geometry();
  register_builtin_backends();
  const Solver solver = make_solver("lm");
  const auto ws = solver.make_workspace(robot);
  SolverOptions options;
  options.time_budget_ms = 5.0;
  options.max_restarts = 1000000;
  SearchHooks hooks;
  hooks.accept = elbow_down;
  std::mt19937_64 rng(4);
  int eligible = 0, solved = 0, refused_returned = 0;
  double time_us = 0.0;
  SolveResult result;
  for (auto _ : state) {
    for (int k = 0; k < kTargets; ++k) {
      const Eigen::Matrix4d target =
          forward_kinematics(robot, test::random_configuration(robot, rng));
      const std::vector<Eigen::VectorXd> truth = test::ur_inverse(geometry, target);
      const bool has_accepted_branch = std::any_of(truth.begin(), truth.end(), elbow_down);
      const Objective objective(robot, target);
      bool found = false;
      const auto start = std::chrono::steady_clock::now();
      if (hook) {
        solver.solve(objective, robot.nominal_configuration(), options, hooks, *ws, result);
        found = result.converged();
        refused_returned += found && !elbow_down(result.q);
      } else {
        solver.solve_all(objective, robot.nominal_configuration(), options, *ws, result);
        const auto solutions = ws->found_solutions();
        found = std::any_of(solutions.begin(), solutions.end(),
                            [](const Solution& solution) { return elbow_down(solution.q); });
      }
      time_us += microseconds_since(start);
      eligible += has_accepted_branch;
      solved += has_accepted_branch && found;
    }
  }
  state.counters["eligible"] = eligible;
  state.counters["success"] = solved / double(std::max(eligible, 1));
  state.counters["refused_returned"] = refused_returned;
  state.counters["us_per_target"] = time_us / kTargets;
}

BENCHMARK_CAPTURE(TracIkDistance, ur5_first, "ur5", Selection::kFirst)->Iterations(1);
BENCHMARK_CAPTURE(TracIkDistance, ur5_closest, "ur5", Selection::kClosest)->Iterations(1);
BENCHMARK_CAPTURE(TracIkDistance, panda_first, "panda", Selection::kFirst)->Iterations(1);
BENCHMARK_CAPTURE(TracIkDistance, panda_closest, "panda", Selection::kClosest)->Iterations(1);
BENCHMARK_CAPTURE(TracIkDistance, iiwa14_first, "iiwa14", Selection::kFirst)->Iterations(1);
BENCHMARK_CAPTURE(TracIkDistance, iiwa14_closest, "iiwa14", Selection::kClosest)->Iterations(1);
BENCHMARK_CAPTURE(SolveAllUr5, budget_5ms, 0)->Iterations(1);
BENCHMARK_CAPTURE(SolveAllUr5, restarts_100, 100)->Iterations(1);
BENCHMARK_CAPTURE(SolveAllUr5, restarts_300, 300)->Iterations(1);
BENCHMARK_CAPTURE(SelfMotion, wam7r, "wam7r")->Iterations(1);
BENCHMARK_CAPTURE(SelfMotion, panda, "panda")->Iterations(1);
BENCHMARK_CAPTURE(AcceptElbowDownUr5, accept_hook, true)->Iterations(1);
BENCHMARK_CAPTURE(AcceptElbowDownUr5, solve_all_then_filter, false)->Iterations(1);

}  // namespace
}  // namespace screwik
