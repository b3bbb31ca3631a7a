// The native solvers with assertions on (Eigen's and the standard library's), whatever the build
// type: a Release build compiles them out and would hide an assertion that aborts. Chains of 2, 3,
// 5 and 7 joints, revolute and prismatic, through every native backend: a run must end with a
// status, never abort, and a converged Θ must reach the target by screwik's FK.
#include <gtest/gtest.h>

#include <vector>

#include "screwik/backends/native.hpp"
#include "screwik/product_of_exponentials.hpp"

#ifdef NDEBUG
#error "this test must be compiled with assertions on"
#endif

namespace screwik {
namespace {

Robot chain(int revolute, int prismatic) {
  std::vector<Joint> joints;
  for (int i = 0; i < revolute; ++i) {
    const Eigen::Vector3d axis = i % 2 == 0 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    joints.push_back(
        Joint::revolute_through("r" + std::to_string(i), axis, Eigen::Vector3d(300.0 * i, 0, 0)));
  }
  for (int i = 0; i < prismatic; ++i) {
    const Eigen::Vector3d axis = i % 2 == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
    joints.push_back(Joint::prismatic("p" + std::to_string(i), axis).with_limits(-200, 200));
  }
  Eigen::Matrix4d home = Eigen::Matrix4d::Identity();
  home(0, 3) = 300.0 * revolute + 100.0;
  return Robot("chain", joints, home, "mm");
}

TEST(NativeAssertions, EveryNativeBackendRunsOnShortAndLongChains) {
  BackendRegistry registry;
  register_native_backends(registry);
  for (const auto& [revolute, prismatic] :
       std::vector<std::pair<int, int>>{{2, 0}, {3, 0}, {0, 3}, {3, 2}, {7, 0}, {5, 2}}) {
    const Robot robot = chain(revolute, prismatic);
    Eigen::VectorXd goal = Eigen::VectorXd::Constant(robot.dof(), 0.3);
    const Objective objective(robot, forward_kinematics(robot, goal));
    const Eigen::VectorXd seed = goal + Eigen::VectorXd::Constant(robot.dof(), 0.05);
    for (const char* name : {"nr", "ccd", "iccd", "niccd", "lm"}) {
      RunOptions options;
      options.tol_rot = 1e-6;
      options.tol_pos = 1e-3;
      const SolveResult result = registry.make(name)->solve(objective, seed, options);
      EXPECT_NE(result.status, SolveStatus::kInvalidInput) << name << ": " << result.message;
      if (!result.converged()) continue;
      const Eigen::Matrix4d pose = forward_kinematics(robot, result.q);
      EXPECT_LE((pose - objective.target()).norm(), 1e-2) << name << " on " << robot.dof();
    }
  }
}

}  // namespace
}  // namespace screwik
