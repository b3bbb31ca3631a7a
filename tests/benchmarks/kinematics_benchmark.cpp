// The cost of one evaluation on the hot path, per robot: forward kinematics (eq. 1), the objective
// (eq. 22), with its gradient (eqs. 33–39) and its Hessian (eqs. 40–53), and the residual with its
// Jacobian (least-squares backends), and the gradient of the posture cost −σ_1⋯σ_r (posture.hpp):
// the analytic one against the central differences of 2n cost() evaluations it replaced, written
// out here as the peer. Each call takes the next of 256 random configurations, so that branch
// prediction and the trigonometric functions see varied inputs.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/posture.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

constexpr std::size_t kConfigurations = 256;  // a power of two: the index wraps with a mask

std::vector<Eigen::VectorXd> random_configurations(const Robot& robot) {
  std::mt19937_64 rng(2024);
  std::vector<Eigen::VectorXd> qs;
  for (std::size_t k = 0; k < kConfigurations; ++k) {
    qs.push_back(test::random_configuration(robot, rng));
  }
  return qs;
}

Eigen::Matrix4d random_target(const Robot& robot) {
  std::mt19937_64 rng(7);
  return forward_kinematics(robot, test::random_configuration(robot, rng));
}

void ForwardKinematics(benchmark::State& state, const std::string& name) {
  const Robot robot = builtin_robot(name);
  const std::vector<Eigen::VectorXd> qs = random_configurations(robot);
  Workspace ws(robot);
  std::size_t k = 0;
  for (auto _ : state) {
    const Eigen::Matrix4d& T = forward_kinematics(robot, qs[k++ & (kConfigurations - 1)], ws);
    benchmark::DoNotOptimize(T);
  }
}

void Value(benchmark::State& state, const std::string& name) {
  const Robot robot = builtin_robot(name);
  const Objective objective(robot, random_target(robot));
  const std::vector<Eigen::VectorXd> qs = random_configurations(robot);
  Workspace ws(robot);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(objective.value(qs[k++ & (kConfigurations - 1)], ws));
  }
}

void ValueGradient(benchmark::State& state, const std::string& name) {
  const Robot robot = builtin_robot(name);
  const Objective objective(robot, random_target(robot));
  const std::vector<Eigen::VectorXd> qs = random_configurations(robot);
  Workspace ws(robot);
  Eigen::VectorXd g(robot.dof());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(objective.value_and_gradient(qs[k++ & (kConfigurations - 1)], ws, g));
    benchmark::DoNotOptimize(g.data());
  }
}

void ValueGradientHessian(benchmark::State& state, const std::string& name) {
  const Robot robot = builtin_robot(name);
  const Objective objective(robot, random_target(robot));
  const std::vector<Eigen::VectorXd> qs = random_configurations(robot);
  Workspace ws(robot);
  Eigen::VectorXd g(robot.dof());
  Eigen::MatrixXd H(robot.dof(), robot.dof());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        objective.value_gradient_hessian(qs[k++ & (kConfigurations - 1)], ws, g, H));
    benchmark::DoNotOptimize(H.data());
  }
}

void ResidualAndJacobian(benchmark::State& state, const std::string& name) {
  const Robot robot = builtin_robot(name);
  const Objective objective(robot, random_target(robot));
  const std::vector<Eigen::VectorXd> qs = random_configurations(robot);
  Workspace ws(robot);
  Vector12d r;
  ResidualJacobian J(12, robot.dof());
  std::size_t k = 0;
  for (auto _ : state) {
    forward_kinematics(robot, qs[k++ & (kConfigurations - 1)], ws);
    objective.residual(ws, r);
    objective.residual_jacobian(ws, J);
    benchmark::DoNotOptimize(r.data());
    benchmark::DoNotOptimize(J.data());
  }
}

void ManipulabilityGradientAnalytic(benchmark::State& state, const std::string& name) {
  const Robot robot = builtin_robot(name);
  const std::vector<Eigen::VectorXd> qs = random_configurations(robot);
  PostureWorkspace posture(robot);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        posture.cost_gradient(robot, PostureKind::kManipulability, qs[k++ & (kConfigurations - 1)])
            .data());
  }
}

void ManipulabilityGradientCentralDifferences(benchmark::State& state, const std::string& name) {
  const Robot robot = builtin_robot(name);
  const std::vector<Eigen::VectorXd> qs = random_configurations(robot);
  PostureWorkspace posture(robot);
  Eigen::VectorXd probe(robot.dof()), gradient(robot.dof());
  std::size_t k = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = qs[k++ & (kConfigurations - 1)];
    for (int i = 0; i < robot.dof(); ++i) {
      const double h = robot.joint(i).is_revolute() ? 1e-6 : 1e-6 * robot.length_scale();
      probe = q;
      probe[i] += h;
      const double plus = posture.cost(robot, PostureKind::kManipulability, probe);
      probe[i] -= 2.0 * h;
      gradient[i] = (plus - posture.cost(robot, PostureKind::kManipulability, probe)) / (2.0 * h);
    }
    benchmark::DoNotOptimize(gradient.data());
  }
}

BENCHMARK_CAPTURE(ForwardKinematics, ur5, std::string("ur5"));
BENCHMARK_CAPTURE(ForwardKinematics, wam7r, std::string("wam7r"));
BENCHMARK_CAPTURE(Value, ur5, std::string("ur5"));
BENCHMARK_CAPTURE(Value, wam7r, std::string("wam7r"));
BENCHMARK_CAPTURE(ValueGradient, ur5, std::string("ur5"));
BENCHMARK_CAPTURE(ValueGradient, wam7r, std::string("wam7r"));
BENCHMARK_CAPTURE(ValueGradientHessian, ur5, std::string("ur5"));
BENCHMARK_CAPTURE(ValueGradientHessian, wam7r, std::string("wam7r"));
BENCHMARK_CAPTURE(ResidualAndJacobian, ur5, std::string("ur5"));
BENCHMARK_CAPTURE(ResidualAndJacobian, wam7r, std::string("wam7r"));
BENCHMARK_CAPTURE(ManipulabilityGradientAnalytic, ur5, std::string("ur5"));
BENCHMARK_CAPTURE(ManipulabilityGradientAnalytic, wam7r, std::string("wam7r"));
BENCHMARK_CAPTURE(ManipulabilityGradientCentralDifferences, ur5, std::string("ur5"));
BENCHMARK_CAPTURE(ManipulabilityGradientCentralDifferences, wam7r, std::string("wam7r"));

}  // namespace
}  // namespace screwik
