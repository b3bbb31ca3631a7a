// What is particular to the Ceres backends ("ceres-lm", "ceres-dogleg"), judged by screwik's own
// forward kinematics of the returned Θ: Ceres' options and the iteration limit. The checks every
// backend passes are in the conformance suite (support/backend_conformance.hpp).
#include "screwik/backends/ceres.hpp"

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

const BackendRegistry& ceres_registry() {
  static BackendRegistry registry;
  static const bool registered = (register_ceres_backends(registry), true);
  (void)registered;
  return registry;
}

class CeresBackendTest : public ::testing::TestWithParam<const char*> {
 protected:
  std::unique_ptr<Backend> backend(const BackendOptions& options = {}) const {
    return ceres_registry().make(GetParam(), options);
  }
};

// The unknown key is checked for every backend in the conformance suite.
TEST_P(CeresBackendTest, RejectsMalformedSettingValues) {
  EXPECT_THROW(backend(BackendSettings{{"function_tolerance", "abc"}}), InputError);
  EXPECT_THROW(backend(BackendSettings{{"initial_trust_region_radius", "0"}}), InputError);
  EXPECT_NO_THROW(backend(BackendSettings{{"function_tolerance", "1e-10"}}));
}

TEST_P(CeresBackendTest, TakesCeresOptionsCheckedByField) {
  EXPECT_NO_THROW(backend(CeresOptions{.function_tolerance = 1e-10}));
  try {
    backend(CeresOptions{.gradient_tolerance = -1.0});
    FAIL() << "a negative gradient_tolerance was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("gradient_tolerance"), std::string::npos)
        << error.what();
  }
  struct OtherOptions {};
  EXPECT_THROW(backend(OtherOptions{}), InputError);
}

TEST_P(CeresBackendTest, StopsAtTheIterationLimit) {
  const Robot robot = builtin_robot("ur5");
  const auto& paper = test::paper_robot("ur5");
  const Objective objective(robot, paper.T_goal_computed);
  const SolveResult result =
      backend()->solve(objective, paper.theta_in.at("in2"), standard_options(1));
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.brief_report();
  EXPECT_EQ(result.iterations, 1);
  EXPECT_FALSE(reaches(objective, result, standard_options(1)));
}

INSTANTIATE_TEST_SUITE_P(Ceres, CeresBackendTest, ::testing::Values("ceres-lm", "ceres-dogleg"));

}  // namespace
}  // namespace screwik
