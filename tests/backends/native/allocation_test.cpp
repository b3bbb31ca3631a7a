// The native backends allocate nothing per solve after warm-up, counted by
// support/allocation_counter (its own executable: the allocator replacement is global).
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stop_token>

#include "screwik/backends/native.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/solver.hpp"
#include "support/allocation_counter.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

// `count` reachable targets: FK of random configurations.
std::vector<Objective> random_objectives(const Robot& robot, int count, std::mt19937_64& rng) {
  std::vector<Objective> objectives;
  for (int k = 0; k < count; ++k) {
    objectives.emplace_back(robot,
                            forward_kinematics(robot, test::random_configuration(robot, rng)));
  }
  return objectives;
}

TEST(NativeAllocation, SolvesAllocateNothingAfterWarmUp) {
  BackendRegistry registry;
  register_native_backends(registry);
  std::mt19937_64 rng(1);
  for (const std::string robot_name : {"ur5", "wam7r", "scara", "stanford"}) {
    const Robot robot = builtin_robot(robot_name);
    std::vector<Objective> objectives;
    std::vector<Eigen::VectorXd> seeds;
    for (int k = 0; k < 10; ++k) {
      objectives.emplace_back(robot,
                              forward_kinematics(robot, test::random_configuration(robot, rng)));
      seeds.push_back(test::random_configuration(robot, rng));
    }
    for (const char* name : {"nr", "ccd", "iccd", "niccd", "lm"}) {
      const auto backend = registry.make(name);
      const auto ws = backend->make_workspace(robot);
      RunOptions options;
      options.max_iterations = 30;
      options.time_budget_ms = 1000.0;
      SolveResult result;
      for (int k = 0; k < 10; ++k) backend->solve(objectives[k], seeds[k], options, *ws, result);
      const long count = test::allocations_during([&] {
        for (int k = 0; k < 10; ++k) backend->solve(objectives[k], seeds[k], options, *ws, result);
      });
      EXPECT_EQ(count, 0) << name << " on " << robot_name;
    }
  }
}

// The default solver as a motion planner calls it: lm through a Solver, with restarts (each
// failed attempt copies its result, message included) and a time budget. Once the workspace has
// seen every message, solving allocates nothing.
TEST(NativeAllocation, SolverWithRestartsAllocatesNothingAfterWarmUp) {
  BackendRegistry registry;
  register_native_backends(registry);
  const Solver solver({registry.make("lm")});
  std::mt19937_64 rng(2);
  for (const std::string robot_name : {"ur5", "wam7r"}) {
    const Robot robot = builtin_robot(robot_name);
    const std::vector<Objective> objectives = random_objectives(robot, 20, rng);
    const Eigen::VectorXd seed = robot.nominal_configuration();
    const auto ws = solver.make_workspace(robot);
    SolverOptions options;
    options.max_restarts = 50;
    options.time_budget_ms = 1000.0;
    SolveResult result;
    int restarted = 0;
    for (const Objective& objective : objectives) {
      solver.solve(objective, seed, options, *ws, result);
      restarted += result.restarts > 0;
    }
    const long count = test::allocations_during([&] {
      for (const Objective& objective : objectives)
        solver.solve(objective, seed, options, *ws, result);
    });
    EXPECT_EQ(count, 0) << robot_name;
    if (robot_name == "ur5") EXPECT_GT(restarted, 0) << "no restart happened: the test shows less";
  }
}

// A search (every criterion but first, and solve_all) keeps its distinct solutions in the
// workspace: once the list has grown to what the targets need, searching allocates nothing.
TEST(NativeAllocation, SearchesAllocateNothingAfterWarmUp) {
  BackendRegistry registry;
  register_native_backends(registry);
  const Solver solver({registry.make("lm")});
  std::mt19937_64 rng(3);
  for (const std::string robot_name : {"ur5", "wam7r"}) {
    const Robot robot = builtin_robot(robot_name);
    const std::vector<Objective> objectives = random_objectives(robot, 5, rng);
    const Eigen::VectorXd seed = robot.nominal_configuration();
    const auto ws = solver.make_workspace(robot);
    SolverOptions options;
    options.max_restarts = 40;
    options.time_budget_ms = std::numeric_limits<double>::infinity();  // the restarts bound it
    SolveResult result;
    const auto search_every_way = [&] {
      for (const Objective& objective : objectives) {
        for (const Selection select :
             {Selection::kClosest, Selection::kManipulability, Selection::kCondition}) {
          options.select = select;
          solver.solve(objective, seed, options, *ws, result);
        }
        solver.solve_all(objective, seed, options, *ws, result);
      }
    };
    search_every_way();
    EXPECT_EQ(test::allocations_during(search_every_way), 0) << robot_name;
    EXPECT_GT(result.solutions_seen, 1) << "no search happened: the test shows less";
  }
}

// With C++ hooks (accept, cost, on_solution, a stop token that can be requested, and consistency
// limits) a search allocates nothing beyond what the std::function objects hold, which are made
// before counting: the hooks see the candidates in the workspace's own storage.
TEST(NativeAllocation, SearchesWithHooksAllocateNothingAfterWarmUp) {
  BackendRegistry registry;
  register_native_backends(registry);
  const Solver solver({registry.make("lm")});
  std::mt19937_64 rng(5);
  const Robot robot = builtin_robot("ur5");
  const std::vector<Objective> objectives = random_objectives(robot, 5, rng);
  const Eigen::VectorXd seed = robot.nominal_configuration();
  const auto ws = solver.make_workspace(robot);
  int calls = 0, seen = 0;
  std::stop_source never;
  SearchHooks hooks;
  hooks.accept = [&](const Eigen::Ref<const Eigen::VectorXd>& q) {
    return q.allFinite() && ++calls % 3 != 0;  // refuses every third candidate
  };
  hooks.cost = [](const Eigen::Ref<const Eigen::VectorXd>& q) { return q.squaredNorm(); };
  hooks.on_solution = [&](const Solution&) { return ++seen > 0; };
  SolverOptions options;
  options.stop = never.get_token();
  options.max_restarts = 40;
  options.time_budget_ms = std::numeric_limits<double>::infinity();
  options.consistency_limits = Eigen::VectorXd::Constant(robot.dof(), 3.0);
  options.consistency_limits[0] = std::numeric_limits<double>::infinity();
  SearchHooks accept_only;
  accept_only.accept = hooks.accept;
  SolveResult result;
  const auto search_with_hooks = [&] {
    for (const Objective& objective : objectives) {
      solver.solve(objective, seed, options, hooks, *ws, result);
      solver.solve(objective, seed, options, accept_only, *ws, result);
      solver.solve_all(objective, seed, options, hooks, *ws, result);
    }
  };
  search_with_hooks();
  EXPECT_EQ(test::allocations_during(search_with_hooks), 0);
  EXPECT_GT(seen, 0) << "no solution reached the hooks: the test shows less";
  EXPECT_GT(result.rejected_by_accept + result.rejected_by_limits, 0);
}

}  // namespace
}  // namespace screwik
