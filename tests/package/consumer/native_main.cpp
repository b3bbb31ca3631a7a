// The native solvers alone: lm made with its typed options, one UR5-like 3-joint solve.
#include <cstdio>
#include <vector>

#include "screwik/backends/native.hpp"
#include "screwik/objective.hpp"
#include "screwik/product_of_exponentials.hpp"

int main() {
  screwik::BackendRegistry registry;
  screwik::register_native_backends(registry);
  const auto lm = registry.make("lm", screwik::LevenbergMarquardtOptions{.stall_iterations = 12});

  std::vector<screwik::Joint> joints = {
      screwik::Joint::revolute("a", Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()),
      screwik::Joint::revolute_through("b", Eigen::Vector3d::UnitY(), {0, 0, 0.1}),
      screwik::Joint::revolute_through("c", Eigen::Vector3d::UnitY(), {0.4, 0, 0.1})};
  Eigen::Matrix4d home = Eigen::Matrix4d::Identity();
  home.topRightCorner<3, 1>() = Eigen::Vector3d(0.8, 0, 0.1);
  const screwik::Robot robot("planar-ish", joints, home, "m");
  const Eigen::Vector3d goal(0.3, -0.5, 0.9);
  const screwik::Objective objective(robot, screwik::forward_kinematics(robot, goal));
  screwik::RunOptions options;
  options.tol_rot = 1e-9;
  const screwik::SolveResult result =
      lm->solve(objective, goal + Eigen::Vector3d::Constant(0.1), options);
  std::printf("%s\n", result.brief_report().c_str());
  std::printf("native solve: %s\n", result.converged() ? "converged" : "failed");
  return result.converged() ? 0 : 1;
}
