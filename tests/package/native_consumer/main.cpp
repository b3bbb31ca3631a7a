// The native solvers by name, linked with screwik::native alone: they are registered into
// BackendRegistry::global() by one explicit call, then made by make_backend and make_solver.
#include <cstdio>
#include <vector>

#include "screwik/backends/native.hpp"
#include "screwik/error.hpp"
#include "screwik/objective.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/registry.hpp"

int main() {
  // Nothing registers itself: until the call, make_backend says what to register.
  try {
    screwik::make_backend("lm");
    std::printf("make_backend found lm before register_native_backends()\n");
    return 1;
  } catch (const screwik::InputError& error) {
    std::printf("before registration: %s\n", error.what());
  }
  screwik::register_native_backends();

  const std::vector<screwik::Joint> joints = {
      screwik::Joint::revolute("a", Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()),
      screwik::Joint::revolute_through("b", Eigen::Vector3d::UnitY(), {0, 0, 0.1}),
      screwik::Joint::revolute_through("c", Eigen::Vector3d::UnitY(), {0.4, 0, 0.1})};
  Eigen::Matrix4d home = Eigen::Matrix4d::Identity();
  home.topRightCorner<3, 1>() = Eigen::Vector3d(0.8, 0, 0.1);
  const screwik::Robot robot("three-joint", joints, home, "m");
  const Eigen::Vector3d goal(0.3, -0.5, 0.9);
  const screwik::Objective objective(robot, screwik::forward_kinematics(robot, goal));
  const Eigen::VectorXd seed = goal + Eigen::Vector3d::Constant(0.1);

  const auto lm =
      screwik::make_backend("lm", screwik::LevenbergMarquardtOptions{.stall_iterations = 12});
  const screwik::SolveResult by_lm = lm->solve(objective, seed);
  std::printf("lm: %s\n", by_lm.converged() ? "converged" : by_lm.brief_report().c_str());

  const screwik::Solver solver = screwik::make_solver("lm+niccd", {{"niccd.max_inner", "5"}});
  const screwik::SolveResult by_chain = solver.solve(objective, seed);
  std::printf("lm+niccd: %s\n",
              by_chain.converged() ? "converged" : by_chain.brief_report().c_str());
  return by_lm.converged() && by_chain.converged() ? 0 : 1;
}
