// Goals other than the pose need no tuning: the default solver with default SolverOptions (no λ,
// tolerance or restart settings) reaches random reachable position, axis and unit-weight goals,
// judged by screwik's FK against each goal's own test.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/registry.hpp"
#include "screwik/verification.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

// How many of `count` random reachable goals of `kind` the default solver reaches from the
// nominal seed with default options.
int reached_with_defaults(const Robot& robot, GoalKind kind, int count, std::uint64_t seed) {
  const Solver solver = make_solver(default_solver_chain());
  auto workspace = solver.make_workspace(robot);
  const SolverOptions defaults;
  const PoseTolerance tolerance{defaults.tol_rot, 1e-9 * robot.length_scale()};
  std::mt19937_64 rng(seed);
  int reached = 0;
  for (int k = 0; k < count; ++k) {
    const Eigen::Matrix4d pose = forward_kinematics(robot, test::random_configuration(robot, rng));
    const Goal goal = Goal::met_by(kind, pose, test::random_unit_vector(rng));
    SolveResult result;
    solver.solve(Objective(robot, goal), robot.nominal_configuration(), defaults, *workspace,
                 result);
    const bool verified = verify(robot, goal, result.q, tolerance).reached();
    EXPECT_EQ(result.converged(), verified) << robot.name() << " " << result.brief_report();
    reached += verified ? 1 : 0;
  }
  return reached;
}

#ifdef SCREWIK_URDF_DIR
// The Panda's first four joints (panda_link0 → panda_link4) cannot reach most orientations at a
// position; asked for the position alone, every reachable one converges.
TEST(GoalDefaults, PandaSubChainReachesEveryRandomPositionWithDefaults) {
  const Robot panda =
      load_robot(std::string(SCREWIK_URDF_DIR) + "/panda.urdf", "panda_link0", "panda_link4");
  ASSERT_EQ(panda.dof(), 4);
  EXPECT_EQ(reached_with_defaults(panda, GoalKind::kPosition, 200, 11), 200);
}

TEST(GoalDefaults, PandaReachesEveryRandomAxisGoalWithDefaults) {
  const Robot panda =
      load_robot(std::string(SCREWIK_URDF_DIR) + "/panda.urdf", "panda_link0", "panda_link8");
  EXPECT_EQ(reached_with_defaults(panda, GoalKind::kAxis, 200, 12), 200);
}
#endif

TEST(GoalDefaults, PaperRobotsReachEveryRandomPositionAndAxisGoalWithDefaults) {
  for (const char* name : {"ur5", "wam7r", "stanford"}) {
    const Robot robot = builtin_robot(name);
    EXPECT_EQ(reached_with_defaults(robot, GoalKind::kPosition, 100, 13), 100) << name;
    EXPECT_EQ(reached_with_defaults(robot, GoalKind::kAxis, 100, 14), 100) << name;
  }
}

// A weighted goal of weights 1 and the pose goal of a reachable target have different objectives
// (θ² against 4(1 − cos θ)) but the same solutions: the default solver's answer to each meets the
// other, judged by screwik's FK.
TEST(GoalDefaults, UnitWeightsAndThePoseGoalShareTheirSolutions) {
  const Robot robot = builtin_robot("ur5");
  const Solver solver = make_solver(default_solver_chain());
  auto workspace = solver.make_workspace(robot);
  const SolverOptions defaults;
  const PoseTolerance tolerance{defaults.tol_rot, 1e-9 * robot.length_scale()};
  std::mt19937_64 rng(15);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Matrix4d pose = forward_kinematics(robot, test::random_configuration(robot, rng));
    const Goal as_pose = Goal::pose(pose), as_weights = Goal::weighted(pose, Vector6d::Ones());
    SolveResult by_pose, by_weights;
    solver.solve(Objective(robot, as_pose), robot.nominal_configuration(), defaults, *workspace,
                 by_pose);
    solver.solve(Objective(robot, as_weights), robot.nominal_configuration(), defaults, *workspace,
                 by_weights);
    ASSERT_TRUE(by_pose.converged() && by_weights.converged()) << k;
    EXPECT_TRUE(verify(robot, as_weights, by_pose.q, tolerance).reached()) << k;
    EXPECT_TRUE(verify(robot, as_pose, by_weights.q, tolerance).reached()) << k;
  }
}

}  // namespace
}  // namespace screwik
