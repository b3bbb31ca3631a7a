// A backend defined outside the library (gauss_newton_backend.hpp) registers with one line,
// passes the conformance suite every built-in backend passes, and records its own step kind —
// without any change to the core.
#include <gtest/gtest.h>

#include "gauss_newton_backend.hpp"
#include "screwik/backends.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "support/backend_conformance.hpp"
#include "support/paper_reference.hpp"

namespace screwik::conformance {
namespace {

// The one registration line.
const bool registered = (extension::register_gauss_newton_backend(BackendRegistry::global()), true);

constexpr const char* kName = "gauss-newton-armijo";

INSTANTIATE_TEST_SUITE_P(Extension, BackendTest, ::testing::Values(BackendCase{kName, 100, 100}));
INSTANTIATE_TEST_SUITE_P(Extension, IterationTracingBackendTest,
                         ::testing::Values(BackendCase{kName, 100, 100}));
// Observed of 60: UR5 51, WAM7R 58; of 30 on the limited UR5: 9. (Not in PaperGoalsTest:
// from the Stanford Arm's Θ_in it ends at a local minimum of f, f = 0.875, where lm's damping
// takes another path.)
INSTANTIATE_TEST_SUITE_P(Extension, RandomTargetsTest,
                         ::testing::Values(BoundedCase{kName, "ur5", 100, 48},
                                           BoundedCase{kName, "wam7r", 100, 55}));
INSTANTIATE_TEST_SUITE_P(Extension, JointLimitsTest,
                         ::testing::Values(BoundedCase{kName, "ur5-limited", 100, 6}));

TEST(ExtensionBackend, IsListedAndMadeByNameInAChain) {
  ASSERT_TRUE(registered);
  EXPECT_TRUE(registry().contains(kName));
  const Solver solver =
      make_solver(std::string(kName) + "+lm", {{"gauss-newton-armijo.armijo", "0.1"}});
  EXPECT_EQ(solver.name(), std::string(kName) + "+lm");
  EXPECT_THROW(make_backend(kName, extension::GaussNewtonOptions{.armijo = 0.5}), InputError);
  EXPECT_THROW(make_backend(kName, BackendSettings{{"max_backtracks", "0"}}), InputError);
}

TEST(ExtensionBackend, RecordsItsOwnStepKind) {
  const Robot robot = builtin_robot("wam7r");
  const auto& paper = test::paper_robot("wam7r");
  RunOptions options;
  options.record_trace = true;
  const SolveResult result = make_backend(kName)->solve(Objective(robot, paper.T_goal_computed),
                                                        paper.theta_in.at("in"), options);
  ASSERT_TRUE(result.converged()) << result.brief_report();
  ASSERT_GE(result.trace.size(), 2u);
  EXPECT_EQ(result.trace[1].step, extension::kArmijoStep);
  EXPECT_STREQ(to_string(result.trace[1].step), "gauss_newton_armijo");
}

}  // namespace
}  // namespace screwik::conformance
