// Choosing among solutions (Selection) and solve_all, against independent truth: Hawkins' closed
// form for UR5, the closed form of a planar 3R arm, and Jacobian measures from finite differences
// of FK and an SVD. Every search here is bounded by a restart count, never by the clock.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "screwik/joint_configuration.hpp"
#include "screwik/lie_group.hpp"
#include "screwik/model_file.hpp"
#include "screwik/objective.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/registry.hpp"
#include "screwik/solver.hpp"
#include "support/random_robots.hpp"
#include "support/solve_checks.hpp"
#include "support/ur_analytic_ik.hpp"

namespace screwik {
namespace {

constexpr double kPi = std::numbers::pi;

using test::search_options;

// The measures by brute force: the body Jacobian column by column, vee(T⁻¹ ∂T/∂θ_i) by central
// differences, linear rows divided by L, then an SVD.
JacobianMeasures measures_by_svd(const Robot& robot, const Eigen::VectorXd& q) {
  const int n = robot.dof();
  const Eigen::Matrix4d T_inverse = inverse_se3(forward_kinematics(robot, q));
  Eigen::MatrixXd J(6, n);
  const double h = 1e-6;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd plus = q, minus = q;
    plus[i] += h;
    minus[i] -= h;
    const Eigen::Matrix4d dT =
        T_inverse * (forward_kinematics(robot, plus) - forward_kinematics(robot, minus)) / (2 * h);
    J.block<3, 1>(0, i) = vee(dT.topLeftCorner<3, 3>());
    J.block<3, 1>(3, i) = dT.topRightCorner<3, 1>() / robot.length_scale();
  }
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  const int rank = std::min(6, n);
  JacobianMeasures out;
  out.manipulability = sigma.head(rank).prod();
  out.inverse_condition = sigma[rank - 1] / sigma[0];
  return out;
}

double criterion(Selection select, const JacobianMeasures& m) {
  return select == Selection::kManipulability ? m.manipulability : m.inverse_condition;
}

// The representative of a within ±2π limits nearest the seed, joint by joint, by enumeration.
Eigen::VectorXd nearest_within_two_turns(const Eigen::VectorXd& a, const Eigen::VectorXd& seed) {
  Eigen::VectorXd out = a;
  for (int j = 0; j < a.size(); ++j) {
    for (int k = -2; k <= 2; ++k) {
      const double candidate = a[j] + 2 * kPi * k;
      if (std::abs(candidate) <= 2 * kPi &&
          std::abs(candidate - seed[j]) < std::abs(out[j] - seed[j])) {
        out[j] = candidate;
      }
    }
  }
  return out;
}

double pose_gap(const Robot& robot, const Eigen::VectorXd& q, const Eigen::Matrix4d& target) {
  const PoseError error = pose_error(forward_kinematics(robot, q), target);
  return std::max(error.rotation, error.position / robot.length_scale());
}

Eigen::VectorXd random_within(const Robot& robot, std::mt19937_64& rng) {
  return test::random_configuration(robot, rng);
}

// Θ uniform in (−π, π] per joint: UR5 targets as in the statistics.
Eigen::VectorXd random_angles(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  Eigen::VectorXd q(6);
  for (double& value : q) value = angle(rng);
  return q;
}

bool contains(const std::vector<Eigen::VectorXd>& set, const Robot& robot, const Eigen::VectorXd& q,
              double distance) {
  return std::any_of(set.begin(), set.end(), [&](const Eigen::VectorXd& member) {
    return solution_distance(robot, member, q) < distance;
  });
}

TEST(AnalyticUr5, EverySolutionReproducesThePoseAndTheGeneratingConfigurationIsAmongThem) {
  const test::UrGeometry geometry = test::ur5_geometry();
  const Robot robot = test::ur_robot(geometry);
  std::mt19937_64 rng(5);
  std::map<std::size_t, int> histogram;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::VectorXd theta = random_angles(rng);
    const Eigen::Matrix4d target = test::ur_forward(geometry, theta);
    ASSERT_LT((forward_kinematics(robot, theta) - target).norm(), 1e-12);  // PoE = DH
    const std::vector<Eigen::VectorXd> solutions = test::ur_inverse(geometry, target);
    for (const Eigen::VectorXd& q : solutions) {
      EXPECT_LT(pose_gap(robot, q, target), 1e-10) << q.transpose();
    }
    EXPECT_TRUE(contains(solutions, robot, theta, 1e-7)) << theta.transpose();
    ++histogram[solutions.size()];
  }
  // Hawkins' statistics on uniform Θ: 8 solutions on about 77 % of poses, never more.
  EXPECT_GT(histogram[8], 1400);
  EXPECT_EQ(histogram.rbegin()->first, 8u);
}

TEST(SolutionDistance, ComparesFullTurnJointsModuloTwoPiAndNearestTurnPicksTheSeedsTurn) {
  const Robot robot = test::ur_robot(test::ur5_geometry());  // every joint ±2π
  EXPECT_TRUE(spans_full_turn(robot.joint(0)));
  EXPECT_FALSE(spans_full_turn(Joint::revolute("r", {0, 0, 1}, {0, 0, 0}).with_limits(-3, 3)));
  EXPECT_TRUE(spans_full_turn(Joint::revolute("r", {0, 0, 1}, {0, 0, 0})));
  Eigen::VectorXd a = Eigen::VectorXd::Constant(6, 0.5), b = a;
  b[2] += 2 * kPi;
  EXPECT_NEAR(solution_distance(robot, a, b), 0.0, 1e-12);
  EXPECT_NEAR(configuration_distance(robot, a, b), 2 * kPi, 1e-12);
  // The turn of the seed when it lies within the limits, else the nearest one that does.
  a[2] = -0.5;
  Eigen::VectorXd seed = a;
  seed[2] = 5.5;
  nearest_turn(robot, a, seed);
  EXPECT_NEAR(a[2], 2 * kPi - 0.5, 1e-12);
  a[2] = 0.5;
  nearest_turn(robot, a, seed);
  EXPECT_NEAR(a[2], 0.5, 1e-12);  // 0.5 + 2π is beyond the limit
}

TEST(JacobianMeasures, MatchAnSvdOfTheFiniteDifferenceBodyJacobian) {
  std::mt19937_64 rng(11);
  std::vector<Robot> robots = {test::ur_robot(test::ur5_geometry()), builtin_robot("wam7r"),
                               builtin_robot("3r"), builtin_robot("stanford")};
  for (int k = 0; k < 4; ++k) robots.push_back(test::random_chain(rng));
  for (const Robot& robot : robots) {
    Workspace ws(robot);
    for (int k = 0; k < 10; ++k) {
      const Eigen::VectorXd q = random_within(robot, rng);
      const JacobianMeasures got = jacobian_measures(robot, q, ws);
      const JacobianMeasures want = measures_by_svd(robot, q);
      EXPECT_NEAR(got.manipulability, want.manipulability, 1e-6 * (1 + want.manipulability))
          << robot.name();
      EXPECT_NEAR(got.inverse_condition, want.inverse_condition, 1e-6) << robot.name();
    }
  }
  // The planar 3R arm: |det J| = l1 l2 |sin θ2| over L² (two linear rows), whatever θ1 and θ3.
  const Robot planar = builtin_robot("3r");
  Workspace ws(planar);
  Eigen::VectorXd q(3);
  q << 0.3, 1.1, -2.0;
  const double L = planar.length_scale();
  EXPECT_NEAR(jacobian_measures(planar, q, ws).manipulability,
              400.0 * 400.0 * std::abs(std::sin(1.1)) / (L * L), 1e-12);
}

TEST(JacobianMeasures, DoNotDependOnTheLengthUnitOrABaseRotation) {
  const Robot metres = test::ur_robot(test::ur5_geometry());
  const Robot millimetres = metres.scaled(1000.0, "mm");
  // The same arm with its base turned: screws Ad_G S, home G M.
  Eigen::Matrix4d G = Eigen::Matrix4d::Identity();
  G.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  std::vector<Joint> joints = metres.joints();
  for (Joint& joint : joints) {
    const Vector6d screw = adjoint(G) * joint.screw();
    joint.omega = screw.head<3>();
    joint.v = screw.tail<3>();
  }
  const Robot turned("turned", joints, G * metres.home(), "m");
  Workspace ws_m(metres), ws_mm(millimetres), ws_turned(turned);
  std::mt19937_64 rng(3);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = random_within(metres, rng);
    const JacobianMeasures m = jacobian_measures(metres, q, ws_m);
    for (const JacobianMeasures other :
         {jacobian_measures(millimetres, q, ws_mm), jacobian_measures(turned, q, ws_turned)}) {
      EXPECT_NEAR(other.manipulability, m.manipulability, 1e-9 * m.manipulability);
      EXPECT_NEAR(other.inverse_condition, m.inverse_condition, 1e-9);
    }
  }
}

// The planar 3R arm (links 400, 400, 400 mm, home along x): the pose (x, y, φ) has the two
// solutions of the 2R arm reaching the wrist p − 400 (cos φ, sin φ).
std::vector<Eigen::VectorXd> planar_3r_inverse(const Eigen::Matrix4d& target) {
  const double phi = std::atan2(target(1, 0), target(0, 0));
  const double wx = target(0, 3) - 400.0 * std::cos(phi);
  const double wy = target(1, 3) - 400.0 * std::sin(phi);
  const double c2 = (wx * wx + wy * wy - 2 * 400.0 * 400.0) / (2 * 400.0 * 400.0);
  std::vector<Eigen::VectorXd> out;
  if (std::abs(c2) > 1.0) return out;
  for (const double theta2 : {std::acos(c2), -std::acos(c2)}) {
    const double theta1 =
        std::atan2(wy, wx) - std::atan2(400.0 * std::sin(theta2), 400.0 + 400.0 * std::cos(theta2));
    Eigen::VectorXd q(3);
    q << wrap_angle(theta1), wrap_angle(theta2), wrap_angle(phi - theta1 - theta2);
    out.push_back(q);
  }
  return out;
}

// A solution's score by brute force (larger is better): for kClosest minus its distance to the
// seed as returned (so the right solution at the wrong turn scores lower), else the measure.
double brute_force_score(Selection select, const Robot& robot, const Eigen::VectorXd& seed,
                         const Eigen::VectorXd& q) {
  return select == Selection::kClosest ? -configuration_distance(robot, q, seed)
                                       : criterion(select, measures_by_svd(robot, q));
}

// The best score over every solution, each at its turn nearest the seed (limits ±2π).
double best_score(Selection select, const Robot& robot, const Eigen::VectorXd& seed,
                  const std::vector<Eigen::VectorXd>& solutions) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Eigen::VectorXd& q : solutions) {
    const Eigen::VectorXd representative =
        robot.joint(0).has_limits ? nearest_within_two_turns(q, seed) : q;
    best = std::max(best, brute_force_score(select, robot, seed, representative));
  }
  return best;
}

// The Solver's choice is one of the true solutions and scores as well as the best of them (ties
// — e.g. UR5's wrist flips have the same manipulability — may go either way).
void expect_best_choice(Selection select, const Robot& robot, const Eigen::VectorXd& seed,
                        const std::vector<Eigen::VectorXd>& truth, const SolveResult& result) {
  EXPECT_TRUE(contains(truth, robot, result.q, 1e-6)) << result.q.transpose();
  const double best = best_score(select, robot, seed, truth);
  EXPECT_GE(brute_force_score(select, robot, seed, result.q), best - 1e-7 * (1 + std::abs(best)))
      << to_string(select) << ": " << result.q.transpose();
}

// UR5 (±2π limits) with its closed form, and lm with a workspace.
class Ur5WithLm : public ::testing::Test {
 protected:
  const test::UrGeometry geometry = test::ur5_geometry();
  const Robot robot = test::ur_robot(geometry);
  const Solver solver = make_solver("lm");
  std::unique_ptr<Solver::Workspace> ws = solver.make_workspace(robot);
};

TEST(Selection, ClosestAndConditionPickTheBruteForceChoiceOnThePlanar3R) {
  const Robot robot = builtin_robot("3r");
  const Solver solver = make_solver("lm");
  auto ws = solver.make_workspace(robot);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 40; ++k) {
    const Eigen::Matrix4d target = forward_kinematics(robot, random_within(robot, rng));
    const std::vector<Eigen::VectorXd> truth = planar_3r_inverse(target);
    ASSERT_EQ(truth.size(), 2u);
    for (const Eigen::VectorXd& q : truth) ASSERT_LT(pose_gap(robot, q, target), 1e-10);
    const Eigen::VectorXd seed = random_within(robot, rng);
    for (const Selection select : {Selection::kClosest, Selection::kCondition}) {
      SolveResult result;
      solver.solve(Objective(robot, target), seed, search_options(select, 30), *ws, result);
      ASSERT_TRUE(result.converged()) << result.brief_report();
      EXPECT_EQ(result.selected_by, select);
      EXPECT_EQ(result.solutions_seen, 2);
      expect_best_choice(select, robot, seed, truth, result);
    }
  }
}

TEST_F(Ur5WithLm, EachCriterionPicksTheBruteForceChoiceAmongTheAnalyticSolutions) {
  std::mt19937_64 rng(13);
  for (int k = 0; k < 15; ++k) {
    const Eigen::VectorXd theta = random_within(robot, rng);
    const Eigen::Matrix4d target = forward_kinematics(robot, theta);
    const std::vector<Eigen::VectorXd> truth = test::ur_inverse(geometry, target);
    const Eigen::VectorXd seed = random_within(robot, rng);
    for (const Selection select :
         {Selection::kClosest, Selection::kManipulability, Selection::kCondition}) {
      SolveResult result;
      solver.solve(Objective(robot, target), seed, search_options(select, 300), *ws, result);
      ASSERT_TRUE(result.converged()) << result.brief_report();
      EXPECT_EQ(result.solutions_seen, static_cast<int>(truth.size())) << "target " << k;
      expect_best_choice(select, robot, seed, truth, result);
    }
  }
}

TEST(Selection, ClosestReturnsTheTurnOfTheSeedOnUr5WithTwoTurnLimits) {
  const Robot robot = test::ur_robot(test::ur5_geometry());
  const Solver solver = make_solver("lm");
  std::mt19937_64 rng(17);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd theta = random_angles(rng);
    // The same configuration a turn away on every joint (still within ±2π), nudged.
    Eigen::VectorXd seed = theta;
    for (double& value : seed) value += (value > 0 ? -2 * kPi : 2 * kPi) + 0.02;
    const SolveResult result = solver.solve(Objective(robot, forward_kinematics(robot, theta)),
                                            seed, search_options(Selection::kClosest, 50));
    ASSERT_TRUE(result.converged()) << result.brief_report();
    EXPECT_TRUE(robot.within_limits(result.q));
    Eigen::VectorXd shifted = seed.array() - 0.02;
    EXPECT_LT(configuration_distance(robot, result.q, shifted), 1e-6)
        << result.q.transpose() << " vs " << shifted.transpose();
  }
}

TEST(Selection, TheSameRobotInMetresAndMillimetresPicksTheSameSolution) {
  const test::UrGeometry geometry = test::ur5_geometry();
  const Robot metres = test::ur_robot(geometry);
  const Robot millimetres = metres.scaled(1000.0, "mm");
  const Solver solver = make_solver("lm");
  std::mt19937_64 rng(19);
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd theta = random_within(metres, rng);
    const Eigen::Matrix4d target = forward_kinematics(metres, theta);
    Eigen::Matrix4d target_mm = target;
    target_mm.topRightCorner<3, 1>() *= 1000.0;
    const Eigen::VectorXd seed = metres.nominal_configuration();
    for (const Selection select : {Selection::kManipulability, Selection::kCondition}) {
      const SolveResult m =
          solver.solve(Objective(metres, target), seed, search_options(select, 300));
      const SolveResult mm =
          solver.solve(Objective(millimetres, target_mm), seed, search_options(select, 300));
      ASSERT_TRUE(m.converged() && mm.converged());
      EXPECT_LT(solution_distance(metres, m.q, mm.q), 1e-6) << to_string(select) << " " << k;
    }
  }
}

TEST(Selection, FirstStopsAtTheFirstSolution) {
  const Robot robot = test::ur_robot(test::ur5_geometry());
  std::mt19937_64 rng(23);
  const Eigen::Matrix4d target = forward_kinematics(robot, random_within(robot, rng));
  const SolveResult result =
      make_solver("lm").solve(Objective(robot, target), robot.nominal_configuration());
  ASSERT_TRUE(result.converged());
  EXPECT_EQ(result.selected_by, Selection::kFirst);
  EXPECT_EQ(result.solutions_seen, 1);
  EXPECT_EQ(result.restarts, result.restart);
}

TEST(Selection, NamesRoundTrip) {
  for (const Selection select : {Selection::kFirst, Selection::kClosest, Selection::kManipulability,
                                 Selection::kCondition}) {
    EXPECT_EQ(parse_selection(to_string(select)), select);
  }
  EXPECT_FALSE(parse_selection("fastest"));
  const std::vector<std::string> expected = {"first", "closest", "manipulability", "condition"};
  EXPECT_EQ(selection_names(), expected);
}

TEST_F(Ur5WithLm, SolveAllFindsEveryAnalyticSolutionWithNoneSpuriousOrDuplicated) {
  std::mt19937_64 rng(29);
  const int poses = 100;
  int complete = 0;
  SolveResult result;
  for (int k = 0; k < poses; ++k) {
    const Eigen::Matrix4d target = forward_kinematics(robot, random_within(robot, rng));
    const std::vector<Eigen::VectorXd> truth = test::ur_inverse(geometry, target);
    solver.solve_all(Objective(robot, target), robot.nominal_configuration(),
                     search_options(Selection::kFirst, 200), *ws, result);
    const std::span<const Solution> found = ws->found_solutions();
    EXPECT_EQ(result.solutions_seen, static_cast<int>(found.size()));
    std::vector<Eigen::VectorXd> found_q;
    bool spurious = false;
    for (const Solution& solution : found) {
      EXPECT_LT(pose_gap(robot, solution.q, target), 1e-8);
      EXPECT_TRUE(robot.within_limits(solution.q));
      EXPECT_FALSE(contains(found_q, robot, solution.q, kSameSolutionDistance)) << "duplicate";
      spurious = spurious || !contains(truth, robot, solution.q, 1e-5);
      found_q.push_back(solution.q);
    }
    EXPECT_FALSE(spurious) << "target " << k;
    const bool all = std::all_of(truth.begin(), truth.end(), [&](const Eigen::VectorXd& q) {
      return contains(found_q, robot, q, 1e-5);
    });
    complete += all && !spurious && found.size() == truth.size();
  }
  EXPECT_GE(complete, 99) << "of " << poses;
}

TEST(SolveAll, SamplesTheSelfMotionOfASevenJointArm) {
  const Robot robot = builtin_robot("wam7r");
  std::mt19937_64 rng(31);
  const Eigen::Matrix4d target = forward_kinematics(robot, random_within(robot, rng));
  const std::vector<Solution> found =
      make_solver("lm").solve_all(Objective(robot, target), robot.nominal_configuration(),
                                  search_options(Selection::kFirst, 60));
  EXPECT_GT(found.size(), 20u);  // a redundant arm: nearly every restart lands elsewhere
  for (std::size_t a = 0; a < found.size(); ++a) {
    EXPECT_LT(pose_gap(robot, found[a].q, target), 1e-8);
    for (std::size_t b = 0; b < a; ++b) {
      EXPECT_GE(solution_distance(robot, found[a].q, found[b].q), kSameSolutionDistance);
    }
  }
}

}  // namespace
}  // namespace screwik
