// What is particular to the KDL backends ("kdl-nr-jl", "kdl-lma"), judged by screwik's own
// forward kinematics of the returned Θ: the PoE → KDL::Chain conversion against screwik's FK,
// the paper's goals (Tables 3–4), KDL's eps, LMA's solutions outside the joint limits (failures),
// slicing, options, the iteration limit and the trace per slice. The checks every backend passes
// are in the conformance suite (support/backend_conformance.hpp).
#include "screwik/backends/kdl.hpp"

#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <random>
#include <stop_token>
#include <string>
#include <vector>

#include "kdl_chain.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/paper_reference.hpp"
#include "support/random_robots.hpp"
#include "support/solve_checks.hpp"

namespace screwik {
namespace {

using test::reaches;
using test::standard_options;

const BackendRegistry& kdl_registry() {
  static BackendRegistry registry;
  static const bool registered = (register_kdl_backends(registry), true);
  (void)registered;
  return registry;
}

// A UR5 whose joints are limited to ±limit rad.
Robot limited_ur5(double limit) {
  const Robot ur5 = builtin_robot("ur5");
  std::vector<Joint> joints = ur5.joints();
  for (Joint& joint : joints) joint.with_limits(-limit, limit);
  return Robot("ur5-limited", joints, ur5.home(), ur5.length_unit());
}

TEST(KdlChain, MetresPerModelUnitFollowsTheModelUnit) {
  const Robot ur5 = builtin_robot("ur5");
  EXPECT_EQ(kdl_backend::metres_per_model_unit(ur5), 1e-3);
  EXPECT_EQ(kdl_backend::metres_per_model_unit(ur5.scaled(1e-3, "m")), 1.0);
  EXPECT_EQ(kdl_backend::metres_per_model_unit(ur5.scaled(0.1, "cm")), 1e-2);
  EXPECT_EQ(kdl_backend::metres_per_model_unit(ur5.scaled(1e-3 / 0.3048, "ft")), 0.3048);
  const Robot unitless = ur5.scaled(1.0, "");
  EXPECT_DOUBLE_EQ(kdl_backend::metres_per_model_unit(unitless), 1.0 / unitless.length_scale());
}

// FK of the converted chain, brought back to model units, equals screwik's FK (eq. 1) for the
// paper's robots and random chains mixing revolute and prismatic joints.
TEST(KdlChain, ForwardKinematicsEqualsScrewiks) {
  std::vector<Robot> robots;
  for (const std::string& name : builtin_robot_names()) robots.push_back(builtin_robot(name));
  std::mt19937_64 rng(3);
  for (int k = 0; k < 10; ++k) robots.push_back(test::random_chain(rng));
  for (const Robot& robot : robots) {
    SCOPED_TRACE(robot.name());
    for (const double scale : {1.0, kdl_backend::metres_per_model_unit(robot)}) {
      const KDL::Chain chain = kdl_backend::to_kdl_chain(robot, scale);
      ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), robot.dof());
      KDL::ChainFkSolverPos_recursive fk(chain);
      KDL::JntArray q_kdl(robot.dof());
      for (int sample = 0; sample < 20; ++sample) {
        const Eigen::VectorXd q = test::random_configuration(robot, rng);
        kdl_backend::to_kdl_joints(robot, q, scale, q_kdl);
        KDL::Frame frame;
        ASSERT_GE(fk.JntToCart(q_kdl, frame), 0);
        const Eigen::Matrix4d kdl_pose = kdl_backend::from_kdl_frame(frame, scale);
        const Eigen::Matrix4d pose = forward_kinematics(robot, q);
        EXPECT_LE((kdl_pose.topLeftCorner<3, 3>() - pose.topLeftCorner<3, 3>()).norm(), 1e-12);
        EXPECT_LE((kdl_pose.topRightCorner<3, 1>() - pose.topRightCorner<3, 1>()).norm(),
                  1e-12 * robot.length_scale());
      }
    }
  }
}

class KdlBackendTest : public ::testing::TestWithParam<const char*> {
 protected:
  std::unique_ptr<Backend> backend(const BackendOptions& options = {}) const {
    return kdl_registry().make(GetParam(), options);
  }
  bool is_lma() const { return std::string(GetParam()) == "kdl-lma"; }
};

// At the standard tolerance both reach every goal of Tables 3–4 from the paper's seeds, except
// NR_JL from UR5's Θ_in2 (the paper's own NR fails there too), which wanders to the iteration
// limit.
TEST_P(KdlBackendTest, ReachesPaperGoalsExceptNrJlFromUr5In2) {
  const auto solver = backend();
  for (const test::PaperRobot& paper : test::paper_robots()) {
    if (!paper.has_goal) continue;
    const Robot robot = builtin_robot(paper.builtin_name);
    const Objective objective(robot, paper.T_goal_computed);
    for (const auto& [seed_name, seed] : paper.theta_in) {
      SCOPED_TRACE(paper.paper_name + " from " + seed_name);
      const RunOptions options = standard_options(500);
      const SolveResult result = solver->solve(objective, seed, options);
      const bool expected = is_lma() || !(paper.builtin_name == "ur5" && seed_name == "in2");
      EXPECT_EQ(reaches(objective, result, options), expected) << result.brief_report();
      EXPECT_EQ(result.converged(), expected) << result.brief_report();
      if (!expected) {
        EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.brief_report();
      }
    }
  }
}

// KDL's twist difference rounds rotations below about 5e-7 rad to zero (Rotation::GetRotAngle
// takes a nearly symmetric matrix for the identity), so it stops short of the strict default
// tolerance: reported as a local minimum, not as converged.
TEST_P(KdlBackendTest, CannotResolveTheStrictToleranceAndSaysSo) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  const Objective objective(robot, paper.T_goal_computed);
  RunOptions options;
  options.max_iterations = 500;
  const SolveResult result = backend()->solve(objective, paper.theta_in.at("in"), options);
  EXPECT_FALSE(reaches(objective, result, options));
  EXPECT_EQ(result.status, SolveStatus::kLocalMinimum) << result.brief_report();
  EXPECT_NE(result.message.find("KDL met its eps"), std::string::npos) << result.message;
  EXPECT_GT(result.err_rot, options.tol_rot);
  EXPECT_LT(result.err_rot, 1e-5);
}

// LMA ignores the limits. Whenever it reaches the pose outside them (and no whole turn brings
// the joints back in), the result is a failure that says so, and its Θ is clamped into the limits
// like every backend's.
TEST(KdlLma, ReportsSolutionsOutsideTheJointLimitsAsFailures) {
  const Robot robot = limited_ur5(1.5);
  const auto solver = kdl_registry().make("kdl-lma");
  auto workspace = solver->make_workspace(robot);
  const RunOptions options = standard_options(300);
  std::mt19937_64 rng(11);
  int outside = 0;
  for (int k = 0; k < 40; ++k) {
    const Objective objective(robot,
                              forward_kinematics(robot, test::random_configuration(robot, rng)));
    const Eigen::VectorXd seed = test::random_configuration(robot, rng);
    SolveResult result;
    solver->solve(objective, seed, options, *workspace, result);
    EXPECT_TRUE(robot.within_limits(result.q)) << result.brief_report();
    if (result.message.find("outside the joint limits") != std::string::npos) {
      ++outside;
      EXPECT_EQ(result.status, SolveStatus::kLocalMinimum) << result.brief_report();
    }
    EXPECT_EQ(result.converged(), reaches(objective, result, options)) << result.brief_report();
  }
  EXPECT_GE(outside, 9);  // observed: 12 of 40
}

// NR_JL keeps no state between iterations, so running it in slices of one iteration or of 50
// gives the same iterates.
TEST(KdlNrJl, SlicingDoesNotChangeTheResult) {
  const Robot robot = builtin_robot("ur5");
  const auto one = kdl_registry().make("kdl-nr-jl", KdlOptions{.slice_iterations = 1});
  const auto fifty = kdl_registry().make("kdl-nr-jl", BackendSettings{{"slice_iterations", "50"}});
  std::mt19937_64 rng(5);
  for (int k = 0; k < 5; ++k) {
    const Objective objective(robot,
                              forward_kinematics(robot, test::random_configuration(robot, rng)));
    const Eigen::VectorXd seed = test::random_configuration(robot, rng);
    const RunOptions options = standard_options(300);
    const SolveResult a = one->solve(objective, seed, options);
    const SolveResult b = fifty->solve(objective, seed, options);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.q, b.q);
  }
}

// The unknown key is checked for every backend in the conformance suite.
TEST_P(KdlBackendTest, RejectsMalformedSettingValues) {
  EXPECT_THROW(backend(BackendSettings{{"slice_iterations", "abc"}}), InputError);
  EXPECT_THROW(backend(BackendSettings{{"slice_iterations", "0"}}), InputError);
  EXPECT_NO_THROW(backend(BackendSettings{{"slice_iterations", "20"}}));
}

TEST_P(KdlBackendTest, TakesKdlOptionsCheckedByField) {
  EXPECT_NO_THROW(backend(KdlOptions{.slice_iterations = 20}));
  try {
    backend(KdlOptions{.slice_iterations = 0});
    FAIL() << "slice_iterations 0 was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("slice_iterations"), std::string::npos)
        << error.what();
  }
  struct OtherOptions {};
  EXPECT_THROW(backend(OtherOptions{}), InputError);
}

// Slices of 5 under a limit of 7: one full slice and one of 2.
TEST_P(KdlBackendTest, StopsExactlyAtTheIterationLimit) {
  const Robot robot = builtin_robot("ur5");
  const auto& paper = test::paper_robot("ur5");
  const Objective objective(robot, paper.T_goal_computed);
  const RunOptions options = standard_options(7);
  const SolveResult result = backend(KdlOptions{.slice_iterations = 5})
                                 ->solve(objective, paper.theta_in.at("in2"), options);
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.brief_report();
  EXPECT_EQ(result.iterations, 7);
  EXPECT_FALSE(reaches(objective, result, options));
}

// One trace entry per slice, the first the seed. (LMA restarts its damping at every slice, so
// slices of a few iterations would cripple it: it gets longer ones here.)
TEST_P(KdlBackendTest, RecordsATraceEntryPerSlice) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  const Objective objective(robot, paper.T_goal_computed);
  const int slice = is_lma() ? 20 : 2;
  RunOptions options = standard_options(500);
  options.record_trace = true;
  const SolveResult result = backend(BackendSettings{{"slice_iterations", std::to_string(slice)}})
                                 ->solve(objective, paper.theta_in.at("in"), options);
  ASSERT_TRUE(result.converged()) << result.brief_report();
  ASSERT_GE(result.trace.size(), 2u);
  EXPECT_EQ(result.trace.front().iteration, 0);
  EXPECT_EQ(result.trace.back().iteration, result.iterations);
  for (std::size_t k = 1; k < result.trace.size(); ++k) {
    EXPECT_LE(result.trace[k].iteration - result.trace[k - 1].iteration, slice);
  }
  EXPECT_NEAR(result.trace.back().err_rot, result.err_rot, 1e-12);
  EXPECT_NEAR(result.trace.back().err_pos, result.err_pos, 1e-9);
}

// A run that can be stopped (RunOptions::stop) checks the stop between slices of at most
// kStoppableSliceIterations, whatever slice_iterations says: a stop ends it within 50 iterations,
// the default slice. Unreachable at tolerances of 0, the run goes to its limit, one trace entry
// per slice.
TEST_P(KdlBackendTest, ARunThatCanBeStoppedSlicesAtMostFiftyIterations) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  const Eigen::Matrix4d far = test::out_of_reach(paper.T_goal_computed);
  RunOptions options = test::to_the_iteration_limit(400);
  options.record_trace = true;
  std::stop_source never;
  options.stop = never.get_token();
  const SolveResult result = backend(KdlOptions{.slice_iterations = 200})
                                 ->solve(Objective(robot, far), paper.theta_in.at("in"), options);
  ASSERT_GT(result.iterations, 50)
      << "the test needs a run longer than a slice: " << result.brief_report();
  for (std::size_t k = 1; k < result.trace.size(); ++k) {
    EXPECT_LE(result.trace[k].iteration - result.trace[k - 1].iteration, kStoppableSliceIterations);
  }
  EXPECT_EQ(kStoppableSliceIterations, KdlOptions{}.slice_iterations);
}

INSTANTIATE_TEST_SUITE_P(Kdl, KdlBackendTest, ::testing::Values("kdl-nr-jl", "kdl-lma"));

}  // namespace
}  // namespace screwik
