// The conformance suite: what every backend must do, judged by screwik's own forward kinematics
// of the returned Θ, never by the backend's claim — registration, options and input validation,
// workspaces that belong to one robot and one backend, the time budget, the objective's λ,
// random reachable UR5 and WAM7R targets, joint limits, traces and concurrent solves.
//
// A test executable links the library screwik_backend_conformance, registers its backends in
// BackendRegistry::global(), and instantiates the suites with its cases:
//   INSTANTIATE_TEST_SUITE_P(Mine, screwik::conformance::BackendTest,
//                            ::testing::Values(screwik::conformance::BackendCase{"mine", 100,
//                            100}));
// Cases name a backend and the bounds observed for it. What is particular to one backend stays in
// its own test file.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "screwik/goal.hpp"
#include "screwik/registry.hpp"

namespace screwik::conformance {

// BackendRegistry::global(), where the executable's main registered the built-in backends
// (support/builtin_backends_main.cpp) and anything else it registers.
const BackendRegistry& registry();

// The cases of `all` whose backend is registered (this build may lack a library).
template <typename Case>
std::vector<Case> registered(const std::vector<Case>& all) {
  std::vector<Case> cases;
  for (const Case& c : all) {
    if (registry().contains(c.backend)) cases.push_back(c);
  }
  return cases;
}

struct BackendCase {
  const char* backend;
  int max_iterations;         // enough for the paper's WAM7R goal from Θ_in
  int concurrent_iterations;  // for the random UR5 targets solved concurrently
};
void PrintTo(const BackendCase& c, std::ostream* out);

// Every backend.
class BackendTest : public ::testing::TestWithParam<BackendCase> {
 protected:
  std::unique_ptr<Backend> backend() const { return registry().make(GetParam().backend); }
  std::string name() const { return GetParam().backend; }
};

// Backends whose trace starts at the seed and ends at the returned Θ, one entry per iteration.
class IterationTracingBackendTest : public BackendTest {};
// Backends that reach the paper's goals (Tables 3–4) from its seeds at the strict tolerance.
class PaperGoalsTest : public BackendTest {};

struct BoundedCase {
  const char* backend;
  const char* robot;  // a built-in robot, or "ur5-limited": UR5 with every joint in ±2 rad
  int max_iterations;
  int min_successes;  // observed minus a margin, see each instantiation
};
void PrintTo(const BoundedCase& c, std::ostream* out);

// 60 random reachable targets from random seeds, standard tolerance, iteration-bounded.
class RandomTargetsTest : public ::testing::TestWithParam<BoundedCase> {};
// 30 random targets on the limited UR5 from seeds outside the limits: every Θ within them.
class JointLimitsTest : public ::testing::TestWithParam<BoundedCase> {};

struct GoalCase {
  const char* backend;
  GoalKind goal;
  const char* robot;  // a built-in robot
  int max_iterations;
  int min_successes;  // of 20, observed minus a margin, see each instantiation
};
void PrintTo(const GoalCase& c, std::ostream* out);

// 20 random reachable goals of one kind (FK of a random Θ; an axis goal's tool axis random; a
// bounded or weighted goal with a free yaw or a box, checked also by its component test),
// solved by a Solver of the backend alone from the nominal seed with up to 20 restarts, standard
// tolerance: the successes are judged by screwik's FK against the goal's own test, and the
// backend claims exactly those.
class GoalsTest : public ::testing::TestWithParam<GoalCase> {};

struct UnsupportedGoalCase {
  const char* backend;
  GoalKind goal;
};
void PrintTo(const UnsupportedGoalCase& c, std::ostream* out);

// A goal the backend cannot solve is invalid_input, with a message naming backend and goal.
class UnsupportedGoalTest : public ::testing::TestWithParam<UnsupportedGoalCase> {};

}  // namespace screwik::conformance
