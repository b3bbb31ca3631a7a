// Solves one UR5 target through the installed package and prints every registered backend.
#include <cstdio>
#include <string>

#include "screwik/backends.hpp"
#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/product_of_exponentials.hpp"

int main() {
  screwik::register_builtin_backends();

  const screwik::Robot robot = screwik::load_robot("ur5");
  Eigen::VectorXd goal(robot.dof());
  goal << 0.4, -0.9, 1.2, 0.3, -0.6, 1.1;
  const screwik::Objective objective(robot, screwik::forward_kinematics(robot, goal));
  const screwik::Solver solver = screwik::make_solver("lm+niccd");
  const Eigen::VectorXd seed = goal + Eigen::VectorXd::Constant(robot.dof(), 0.2);
  const screwik::SolveResult result = solver.solve(objective, seed);
  std::printf("solve: %s\n", result.brief_report().c_str());
  std::printf("solve: %s\n", result.converged() ? "converged" : "failed");

  for (const screwik::BackendInfo& info : screwik::BackendRegistry::global().list()) {
    std::printf("backend: %s\n", info.name.c_str());
  }
  std::string built;
  for (const std::string& library : screwik::built_backend_libraries()) {
    built += (built.empty() ? "" : ",") + library;
  }
  std::printf("built backend libraries: %s\n", built.c_str());
  std::printf("config backend libraries: %s\n", SCREWIK_CONFIG_BACKENDS);
  return result.converged() ? 0 : 1;
}
