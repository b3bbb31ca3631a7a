// What is particular to the NLopt backends ("nlopt-lbfgs", "nlopt-slsqp", "nlopt-tnewton"),
// judged by screwik's own forward kinematics of the returned Θ: NLopt's options and the evaluation
// limit. The checks every backend passes are in the conformance suite
// (support/backend_conformance.hpp).
#include "screwik/backends/nlopt.hpp"

#include <gtest/gtest.h>

#include <string>

#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/paper_reference.hpp"
#include "support/solve_checks.hpp"

namespace screwik {
namespace {

using test::reaches;
using test::standard_options;

const BackendRegistry& nlopt_registry() {
  static BackendRegistry registry;
  static const bool registered = (register_nlopt_backends(registry), true);
  (void)registered;
  return registry;
}

class NloptBackendTest : public ::testing::TestWithParam<const char*> {
 protected:
  std::unique_ptr<Backend> backend(const BackendOptions& options = {}) const {
    return nlopt_registry().make(GetParam(), options);
  }
  // The factor on f that the algorithm gets when NloptOptions::objective_scale is unset.
  double own_objective_scale() const {
    return std::string(GetParam()) == "nlopt-slsqp" ? 1.0 : 100.0;
  }
};

// The unknown key is checked for every backend in the conformance suite.
TEST_P(NloptBackendTest, RejectsMalformedSettingValues) {
  EXPECT_THROW(backend(BackendSettings{{"ftol_rel", "abc"}}), InputError);
  EXPECT_THROW(backend(BackendSettings{{"xtol_rel", "-1"}}), InputError);
  EXPECT_THROW(backend(BackendSettings{{"objective_scale", "0"}}), InputError);
  EXPECT_NO_THROW(backend(BackendSettings{{"ftol_rel", "1e-10"}, {"objective_scale", "10"}}));
}

TEST_P(NloptBackendTest, TakesNloptOptionsCheckedByField) {
  EXPECT_NO_THROW(backend(NloptOptions{.ftol_rel = 1e-10, .objective_scale = 10.0}));
  try {
    backend(NloptOptions{.objective_scale = 0.0});
    FAIL() << "objective_scale 0 was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("objective_scale"), std::string::npos) << error.what();
  }
  struct OtherOptions {};
  EXPECT_THROW(backend(OtherOptions{}), InputError);
}

// An unset objective_scale is the algorithm's own factor, whether the options come as a struct or
// as settings.
TEST_P(NloptBackendTest, UnsetObjectiveScaleIsTheAlgorithmsOwn) {
  const Robot robot = builtin_robot("ur5");
  const auto& paper = test::paper_robot("ur5");
  const Objective objective(robot, paper.T_goal_computed);
  const Eigen::VectorXd& seed = paper.theta_in.at("in1");
  const RunOptions options = standard_options(200);
  const SolveResult unset = backend()->solve(objective, seed, options);
  const SolveResult own = backend(NloptOptions{.objective_scale = own_objective_scale()})
                              ->solve(objective, seed, options);
  const SolveResult set =
      backend(BackendSettings{{"objective_scale", std::to_string(own_objective_scale())}})
          ->solve(objective, seed, options);
  EXPECT_EQ(unset.q, own.q);
  EXPECT_EQ(unset.iterations, own.iterations);
  EXPECT_EQ(unset.q, set.q);
  EXPECT_EQ(unset.iterations, set.iterations);
}

// One iteration is one evaluation of f and ∇f after the seed's: max_iterations = 5 allows six.
TEST_P(NloptBackendTest, StopsAfterMaxIterationsEvaluationsBeyondTheSeed) {
  const Robot robot = builtin_robot("ur5");
  const auto& paper = test::paper_robot("ur5");
  const Objective objective(robot, paper.T_goal_computed);
  RunOptions options = standard_options(5);
  options.record_trace = true;
  const SolveResult result = backend()->solve(objective, paper.theta_in.at("in2"), options);
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.brief_report();
  EXPECT_EQ(result.iterations, 5);
  EXPECT_EQ(result.trace.size(), 6u);
  EXPECT_FALSE(reaches(objective, result, options));
}

INSTANTIATE_TEST_SUITE_P(Nlopt, NloptBackendTest,
                         ::testing::Values("nlopt-lbfgs", "nlopt-slsqp", "nlopt-tnewton"));

}  // namespace
}  // namespace screwik
