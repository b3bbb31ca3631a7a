// The hot path allocates nothing after warm-up: every evaluation writes into a
// preallocated Workspace and caller-owned outputs (counted by support/allocation_counter).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/allocation_counter.hpp"
#include "support/random_robots.hpp"

namespace {
// Writes the compiler cannot drop, so that it cannot elide the allocations the self-test makes.
void* volatile escaped_pointer = nullptr;
volatile double escaped_value = 0.0;
}  // namespace

namespace screwik {
namespace {

using test::allocations_during;

TEST(Allocation, TheCounterSeesNewMallocAndEigenDynamicMatrices) {
  EXPECT_EQ(allocations_during([] {
              int* p = new int(1);
              escaped_pointer = p;
              delete p;
            }),
            1);
  EXPECT_EQ(allocations_during([] {
              void* p = std::malloc(16);
              escaped_pointer = p;
              std::free(p);
            }),
            1);
  EXPECT_EQ(allocations_during([] {
              const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(7, 7);
              escaped_value = m.sum();
            }),
            1);
  EXPECT_EQ(allocations_during([] {
              const std::string s(100, 'x');
              escaped_value = s[static_cast<std::size_t>(escaped_value) % s.size()];
            }),
            1);
}

// Every evaluation a solver runs per iteration, repeated on preallocated storage.
void evaluate_everything(const Robot& robot, const Objective& objective, const Eigen::VectorXd& q,
                         Workspace& ws, Eigen::VectorXd& g, Eigen::MatrixXd& H, Vector12d& r,
                         ResidualJacobian& J, Eigen::Matrix<double, 6, Eigen::Dynamic>& Js,
                         double& sink) {
  sink += forward_kinematics(robot, q, ws)(0, 3);
  space_jacobian(ws, Js);
  sink += objective.value(ws);
  objective.gradient(ws, g);
  objective.hessian(ws, H);
  objective.residual(ws, r);
  objective.residual_jacobian(ws, J);
  sink += objective.pose_error(ws).position;
  sink += objective.value(q, ws);
  sink += objective.value_and_gradient(q, ws, g);
  sink += objective.value_gradient_hessian(q, ws, g, H);
  sink += objective.pose_error(q, ws).rotation;
  sink += g[0] + H(0, 0) + r[0] + J(0, 0) + Js(0, 0);
}

void expect_no_allocation(const Robot& robot) {
  std::mt19937_64 rng(51);
  const int n = robot.dof();
  const Objective objective(robot,
                            forward_kinematics(robot, test::random_configuration(robot, rng)));
  std::vector<Eigen::VectorXd> configurations;
  for (int k = 0; k < 50; ++k) configurations.push_back(test::random_configuration(robot, rng));
  Workspace ws(robot);
  Eigen::VectorXd g(n);
  Eigen::MatrixXd H(n, n);
  Vector12d r;
  ResidualJacobian J(12, n);
  Eigen::Matrix<double, 6, Eigen::Dynamic> Js(6, n);
  double sink = 0.0;
  // Warm-up.
  evaluate_everything(robot, objective, configurations[0], ws, g, H, r, J, Js, sink);
  const long count = allocations_during([&] {
    for (int repeat = 0; repeat < 20; ++repeat) {
      for (const Eigen::VectorXd& q : configurations) {
        evaluate_everything(robot, objective, q, ws, g, H, r, J, Js, sink);
      }
    }
  });
  EXPECT_EQ(count, 0) << robot.name() << " allocated " << count << " times in 1000 evaluations";
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(Allocation, Ur5EvaluationsAllocateNothingAfterWarmUp) {
  expect_no_allocation(builtin_robot("ur5"));
}

TEST(Allocation, Wam7rEvaluationsAllocateNothingAfterWarmUp) {
  expect_no_allocation(builtin_robot("wam7r"));
}

TEST(Allocation, RandomChainEvaluationsAllocateNothingAfterWarmUp) {
  std::mt19937_64 rng(52);
  test::RandomChainOptions options;
  options.min_dof = 8;
  for (int k = 0; k < 3; ++k) expect_no_allocation(test::random_chain(rng, options));
}

}  // namespace
}  // namespace screwik
