// The closed-form updates inside CCD and ICCD, against a dense scan or the exact linear solve.
#include "coordinate_descent.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "iccd_pass.hpp"
#include "native_workspace.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/random_robots.hpp"

namespace screwik::native {
namespace {

constexpr double kPi = 3.14159265358979323846;

// f along joint j with the others fixed at q.
double value_along(const Objective& objective, Eigen::VectorXd q, int j, double theta,
                   Workspace& ws) {
  q[j] = theta;
  return objective.value(q, ws);
}

// The lowest f on a grid of 20,000 intervals over the joint's range, searched coarse to fine: f
// along one joint is a trigonometric polynomial of degree 2 (a quadratic for a prismatic joint),
// whose valleys are far wider than every 10th point's spacing, so the grid is scanned at every 10th
// point and then at every point within 10 of the best of those.
double dense_scan_minimum(const Objective& objective, const Eigen::VectorXd& q, int j,
                          Workspace& ws) {
  const Joint& joint = objective.robot().joint(j);
  const double lo = joint.has_limits ? joint.lower : -kPi;
  const double hi = joint.has_limits ? joint.upper : kPi;
  constexpr int kPoints = 20000, kCoarse = 10;
  const auto at = [&](int k) {
    return value_along(objective, q, j, lo + (hi - lo) * k / kPoints, ws);
  };
  double best = std::numeric_limits<double>::infinity();
  int best_k = 0;
  for (int k = 0; k <= kPoints; k += kCoarse) {
    const double f = at(k);
    if (f < best) {
      best = f;
      best_k = k;
    }
  }
  for (int k = std::max(0, best_k - kCoarse); k <= std::min(kPoints, best_k + kCoarse); ++k) {
    best = std::min(best, at(k));
  }
  return best;
}

TEST(CoordinateDescent, OneJointUpdateIsTheGlobalMinimiserAlongThatJoint) {
  std::mt19937_64 rng(11);
  for (const std::string name : {"ur5", "scara", "stanford", "wam7r"}) {
    const Robot robot = builtin_robot(name);
    Workspace ws(robot);
    std::vector<Eigen::Matrix4d> suffix(static_cast<std::size_t>(robot.dof()));
    for (int trial = 0; trial < 10; ++trial) {
      const Objective objective(robot,
                                forward_kinematics(robot, test::random_configuration(robot, rng)));
      const Eigen::VectorXd q = test::random_configuration(robot, rng);
      for (int j = 0; j < robot.dof(); ++j) {
        Eigen::VectorXd updated = q;
        coordinate_sweep(objective, updated, j, 1, ws, suffix);
        const double f_update = objective.value(updated, ws);
        // The scan's grid spacing bounds how far above the true minimum it can be.
        EXPECT_LE(f_update, dense_scan_minimum(objective, q, j, ws) + 1e-9)
            << name << " joint " << j;
        for (int k = 0; k < robot.dof(); ++k) {
          if (k != j) EXPECT_EQ(updated[k], q[k]);
        }
      }
    }
  }
}

TEST(CoordinateDescent, RevoluteUpdateStaysWithinLimitsAtTheBetterEnd) {
  std::vector<Joint> joints = {Joint::revolute("a", {0, 0, 1}, {0, 0, 0}).with_limits(-0.2, 0.3),
                               Joint::revolute_through("b", {0, 1, 0}, {100, 0, 0})};
  Eigen::Matrix4d home = Eigen::Matrix4d::Identity();
  home(0, 3) = 300;
  const Robot robot("limited", joints, home, "mm");
  Workspace ws(robot);
  std::vector<Eigen::Matrix4d> suffix(2);
  // Target at joint a = 2 rad: outside [−0.2, 0.3], so the best feasible angle is 0.3.
  const Objective objective(robot, forward_kinematics(robot, Eigen::Vector2d(2.0, 0.4)));
  Eigen::VectorXd q = Eigen::Vector2d(0.0, 0.4);
  coordinate_sweep(objective, q, 0, 1, ws, suffix);
  EXPECT_DOUBLE_EQ(q[0], 0.3);
  EXPECT_LE(objective.value(q, ws),
            dense_scan_minimum(objective, Eigen::Vector2d(0, 0.4), 0, ws) + 1e-12);
}

TEST(CoordinateDescent, PrismaticGroupReachesTheLinearSolveMinimiser) {
  // Consecutive, non-perpendicular prismatic joints (eqs. 57–67 as corrected): f restricted to
  // the run is quadratic with Hessian 2λVᵀV, so its minimiser solves VᵀV θ = Vᵀ(P_t − P_a).
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Joint> joints = {Joint::revolute("r", {0, 0, 1}, {0, 0, 0})};
    std::normal_distribution<double> normal;
    Eigen::Vector3d base(normal(rng), normal(rng), normal(rng));
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d =
          (base.normalized() + 0.8 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng)))
              .normalized();
      joints.push_back(Joint::prismatic("d" + std::to_string(k), d));
    }
    Eigen::Matrix4d home = Eigen::Matrix4d::Identity();
    home.topLeftCorner<3, 3>() = test::random_rotation(rng);
    home.topRightCorner<3, 1>() = Eigen::Vector3d(300, 100, 50);
    const Robot robot("prismatic-run", joints, home, "mm");
    NativeWorkspace ws(robot);
    Eigen::Matrix4d target = forward_kinematics(robot, Eigen::Vector4d(0.3, 40, -70, 20));
    target.topRightCorner<3, 1>() += Eigen::Vector3d(5, -3, 2);  // not reachable exactly
    const Objective objective(robot, target);
    Eigen::VectorXd q = Eigen::Vector4d(0.1, 0, 0, 0);
    iccd_update_group(objective, {}, {GroupKind::kPrismaticRun, 1, 3}, q, ws);

    // Exact minimiser over the three prismatic joints, the revolute joint fixed.
    Eigen::Matrix3d V;
    for (int k = 0; k < 3; ++k) V.col(k) = joints[static_cast<std::size_t>(k + 1)].v;
    const Eigen::Matrix3d Rz = exp_so3(Eigen::Vector3d(0, 0, 1), q[0]);
    const Eigen::Vector3d p0 = Rz * home.topRightCorner<3, 1>();
    const Eigen::Vector3d exact =
        (Rz * V).colPivHouseholderQr().solve(target.topRightCorner<3, 1>() - p0);
    EXPECT_NEAR((q.tail<3>() - exact).norm(), 0.0, 1e-6) << "trial " << trial;
  }
}

TEST(CoordinateDescent, ParallelRevoluteGroupUpdateNeverRaisesFAndEndsStationary) {
  std::mt19937_64 rng(23);
  const Robot ur5 = builtin_robot("ur5");
  const Robot scara = builtin_robot("scara");
  int checked = 0;
  for (const Robot* robot : {&ur5, &scara}) {
    NativeWorkspace ws(*robot);
    const JointGroup group = robot == &ur5 ? JointGroup{GroupKind::kParallelRevolute, 1, 3}
                                           : JointGroup{GroupKind::kParallelRevolute, 0, 2};
    for (int trial = 0; trial < 200; ++trial) {
      const Objective objective(
          *robot, forward_kinematics(*robot, test::random_configuration(*robot, rng)));
      Eigen::VectorXd q = test::random_configuration(*robot, rng);
      const double before = objective.value(q, ws.kinematics);
      NiccdOptions parameters;
      parameters.max_inner = 200;
      iccd_update_group(objective, parameters, group, q, ws);
      const double after = objective.value(q, ws.kinematics);
      EXPECT_LE(after, before * (1 + 1e-14));

      Eigen::VectorXd g(group.size);
      Eigen::MatrixXd H(group.size, group.size);
      objective.gradient(ws.kinematics, g, group.first);
      objective.hessian(ws.kinematics, H, group.first);
      const double min_eigenvalue =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues()[0];
      // Stationary to the scale of the group's curvature, and no direction of descent left.
      EXPECT_LE(g.norm(), 1e-6 * std::max(1.0, H.norm())) << "trial " << trial;
      EXPECT_GE(min_eigenvalue, -1e-6 * std::max(1.0, H.norm())) << "trial " << trial;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 400);
}

// The budget's mechanism, not its timing: a deadline already passed ends a pass or a group's inner
// loop after one inner step, where without one the same inputs take several.
TEST(CoordinateDescent, PassedDeadlineStopsAfterOneInnerStep) {
  std::mt19937_64 rng(29);
  const Robot ur5 = builtin_robot("ur5");
  NativeWorkspace ws(ur5);
  const JointGroup group{GroupKind::kParallelRevolute, 1, 3};
  NiccdOptions parameters;
  parameters.max_inner = 200;
  int longer_without = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Objective objective(ur5, forward_kinematics(ur5, test::random_configuration(ur5, rng)));
    const Eigen::VectorXd seed = test::random_configuration(ur5, rng);
    Eigen::VectorXd q = seed;
    EXPECT_EQ(iccd_update_group(objective, parameters, group, q, ws, Deadline::passed_already()),
              1);
    q = seed;
    EXPECT_EQ(iccd_pass(objective, parameters, q, ws, Deadline::passed_already()), 1);
    q = seed;
    const int free_group = iccd_update_group(objective, parameters, group, q, ws);
    q = seed;
    const int free_pass = iccd_pass(objective, parameters, q, ws);
    EXPECT_GE(free_pass, static_cast<int>(ws.groups.size()));
    if (free_group > 1) ++longer_without;
  }
  EXPECT_GT(longer_without, 10);
}

}  // namespace
}  // namespace screwik::native
