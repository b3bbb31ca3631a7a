// The native backends behind the Backend interface: input checks, limits, budgets, threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "screwik/backends.hpp"
#include "screwik/backends/native.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "support/paper_reference.hpp"
#include "support/random_robots.hpp"

namespace screwik {
namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kNative[] = {"nr", "ccd", "iccd", "niccd", "lm"};

TEST(NativeBackends, AreRegisteredWithDescriptions) {
  register_builtin_backends();
  for (const char* name : kNative) {
    ASSERT_TRUE(BackendRegistry::global().contains(name)) << name;
    EXPECT_EQ(make_backend(name)->name(), name);
    EXPECT_FALSE(make_backend(name)->description().empty());
  }
}

// Settings are parsed into each backend's options struct once, when the backend is made.
TEST(NativeBackends, UnknownSettingIsAnErrorNamingBackendAndKey) {
  for (const char* name : kNative) {
    try {
      make_backend(name, BackendSettings{{"no_such_key", "1"}});
      FAIL() << name << " accepted an unknown key";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("no_such_key"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(make_backend("niccd", BackendSettings{{"max_inner", "many"}}), InputError);
  EXPECT_THROW(make_backend("niccd", BackendSettings{{"newton", "magic"}}), InputError);
  EXPECT_THROW(make_backend("nr", BackendSettings{{"max_inner", "5"}}), InputError);  // niccd's
  EXPECT_NO_THROW(make_backend("niccd", BackendSettings{{"newton", "pinv"}, {"max_inner", "5"}}));
}

TEST(NativeBackends, TypedOptionsAreCheckedWhenTheBackendIsMade) {
  EXPECT_NO_THROW(make_backend("niccd", NiccdOptions{.max_inner = 5}));
  EXPECT_NO_THROW(make_backend("ccd", NativeOptions{.stall_iterations = 10}));
  try {
    make_backend("iccd", NiccdOptions{.rescale_factor = 0.0});
    FAIL() << "accepted rescale_factor = 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'iccd'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rescale_factor"), std::string::npos) << e.what();
  }
  // Each backend takes its own struct: nr takes NativeOptions, not NiccdOptions.
  try {
    make_backend("nr", NiccdOptions{});
    FAIL() << "nr accepted NiccdOptions";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("NativeOptions"), std::string::npos) << e.what();
  }
}

// A typed option and the same setting as text make the same backend: the same iterates.
TEST(NativeBackends, TypedOptionsAndSettingsAgree) {
  const Robot robot = builtin_robot("ur5");
  const test::PaperRobot& paper = test::paper_robot("ur5");
  const Objective objective(robot, paper.T_goal_computed);
  const SolveResult typed =
      make_backend("niccd", NiccdOptions{.newton = NewtonMode::kPseudoinverse})
          ->solve(objective, paper.theta_in.at("in1"));
  const SolveResult text = make_backend("niccd", BackendSettings{{"newton", "pinv"}})
                               ->solve(objective, paper.theta_in.at("in1"));
  const SolveResult safeguarded = make_backend("niccd")->solve(objective, paper.theta_in.at("in1"));
  EXPECT_EQ(typed.q, text.q);
  EXPECT_EQ(typed.iterations, text.iterations);
  EXPECT_NE(typed.iterations, safeguarded.iterations);  // the setting did change something
}

TEST(NativeBackends, BadSeedsComeBackAsInvalidInput) {
  const Robot robot = builtin_robot("ur5");
  const Objective objective(robot, robot.home());
  for (const char* name : kNative) {
    auto backend = make_backend(name);
    const SolveResult short_seed = backend->solve(objective, Eigen::VectorXd::Zero(5));
    EXPECT_EQ(short_seed.status, SolveStatus::kInvalidInput);
    EXPECT_NE(short_seed.message.find("6 joints"), std::string::npos) << short_seed.message;
    Eigen::VectorXd nan_seed = Eigen::VectorXd::Zero(6);
    nan_seed[2] = std::nan("");
    EXPECT_EQ(backend->solve(objective, nan_seed).status, SolveStatus::kInvalidInput);
    RunOptions bad_tolerance;
    bad_tolerance.tol_rot = -1.0;
    EXPECT_EQ(backend->solve(objective, Eigen::VectorXd::Zero(6), bad_tolerance).status,
              SolveStatus::kInvalidInput);
  }
}

TEST(NativeBackends, RejectRobotsLargerThanTheirFixedCapacity) {
  std::vector<Joint> joints;
  for (int i = 0; i < 65; ++i) {
    joints.push_back(Joint::revolute_through("j" + std::to_string(i), {0, 0, 1}, {10.0 * i, 0, 0}));
  }
  const Robot snake("snake", joints, Eigen::Matrix4d::Identity());
  EXPECT_THROW(make_backend("niccd")->make_workspace(snake), InputError);
}

TEST(NativeBackends, ReturnedConfigurationsAreWithinLimitsAndContinuousJointsWrapped) {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 40; ++trial) {
    const Robot robot = test::random_chain(rng, {.min_dof = 3, .max_dof = 7});
    const Eigen::Matrix4d target =
        forward_kinematics(robot, test::random_configuration(robot, rng));
    // Seeds outside the limits and far from (−π, π] are projected first.
    Eigen::VectorXd seed = 10.0 * test::random_configuration(robot, rng);
    for (const char* name : kNative) {
      RunOptions options;
      options.max_iterations = 30;
      const SolveResult result = make_backend(name)->solve(Objective(robot, target), seed, options);
      EXPECT_TRUE(robot.within_limits(result.q)) << name << " trial " << trial;
      for (int i = 0; i < robot.dof(); ++i) {
        if (robot.joint(i).is_continuous()) {
          EXPECT_GT(result.q[i], -kPi) << name;
          EXPECT_LE(result.q[i], kPi) << name;
        }
      }
      // The reported errors are screwik's own FK of the returned Θ.
      const PoseError error = pose_error(forward_kinematics(robot, result.q), target);
      EXPECT_DOUBLE_EQ(result.err_rot, error.rotation);
      EXPECT_DOUBLE_EQ(result.err_pos, error.position);
    }
  }
}

TEST(NativeBackends, NiccdSolvesRandomMixedChainsAboutAsOftenAsNewtonRaphson) {
  // Random 6–8 joint chains (parallel revolute runs, non-perpendicular prismatic runs, random
  // axes) from random seeds, 100 iterations, default tolerances; every result checked by FK.
  // Observed on these 200 chains: NICCD 190, NR 131. Single seeds fail often on such chains: the
  // Solver's restarts are what make them reliable (tests/core/solver).
  std::mt19937_64 rng(7);
  int niccd = 0, nr = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Robot robot = test::random_chain(rng, {.min_dof = 6, .max_dof = 8, .limits = false});
    const Eigen::Matrix4d target =
        forward_kinematics(robot, test::random_configuration(robot, rng));
    const Eigen::VectorXd seed = test::random_configuration(robot, rng);
    for (const char* name : {"niccd", "nr"}) {
      const SolveResult result = make_backend(name)->solve(Objective(robot, target), seed);
      const PoseError error = pose_error(forward_kinematics(robot, result.q), target);
      const bool reached = error.rotation <= 1e-9 && error.position <= 1e-9 * robot.length_scale();
      EXPECT_EQ(result.converged(), reached) << name << " trial " << trial;
      (std::string(name) == "niccd" ? niccd : nr) += reached;
    }
  }
  EXPECT_GE(niccd, nr - 5) << "niccd " << niccd << ", nr " << nr << " of 200";
  EXPECT_GE(niccd, 180);
}

// ‖∇f‖ projected on the feasible directions at q (a joint on a limit keeps only the component
// whose descent −∂f/∂θᵢ points into the limits), prismatic components multiplied by L so that
// it does not depend on the length unit.
double projected_gradient_norm(const Objective& objective, const Eigen::VectorXd& q) {
  const Robot& robot = objective.robot();
  Workspace ws(robot);
  Eigen::VectorXd g(robot.dof());
  objective.value_and_gradient(q, ws, g);
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& joint = robot.joint(i);
    if (joint.is_prismatic()) g[i] *= robot.length_scale();
    if (joint.has_limits && q[i] <= joint.lower) g[i] = std::min(g[i], 0.0);
    if (joint.has_limits && q[i] >= joint.upper) g[i] = std::max(g[i], 0.0);
  }
  return g.norm();
}

TEST(NativeBackends, NiccdStopsOnlyWhereTheProjectedGradientVanishesOnRandomLimitedChains) {
  // Random 5–8-joint chains with limits, mixed revolute and prismatic, from the nominal seed,
  // 100 iterations at the standard tolerance. A run that fails must have reached a stationary
  // point of f within the limits (one the escapes could not leave), not be creeping. A run cut
  // off by the iteration limit may still be on its way: it is continued for up to 2,000
  // iterations and must then converge or be at such a point. (Where a hard case stands after 100
  // iterations depends on the last bits of the arithmetic: g++ and clang differ on a few trials.)
  std::mt19937_64 rng(31);
  int converged = 0;
  int cut_off = 0;
  const auto expect_stationary = [](const Objective& objective, const SolveResult& result,
                                    int trial) {
    EXPECT_LT(projected_gradient_norm(objective, result.q), 1e-6)
        << "trial " << trial << ", f = " << result.f;
  };
  for (int trial = 0; trial < 300; ++trial) {
    const Robot robot = test::random_chain(rng, {.min_dof = 5, .max_dof = 8});
    const Objective objective(robot,
                              forward_kinematics(robot, test::random_configuration(robot, rng)));
    RunOptions options;
    options.tol_rot = 1e-5;
    options.tol_pos = 0.01;
    const auto niccd = make_backend("niccd");
    const SolveResult result = niccd->solve(objective, robot.nominal_configuration(), options);
    if (result.converged()) {
      ++converged;
      continue;
    }
    if (result.status != SolveStatus::kIterationLimit) {
      expect_stationary(objective, result, trial);
      continue;
    }
    ++cut_off;
    options.max_iterations = 2000;
    const SolveResult continued = niccd->solve(objective, result.q, options);
    if (!continued.converged()) expect_stationary(objective, continued, trial);
  }
  EXPECT_GE(converged, 270);
  EXPECT_LE(cut_off, 30);
}

TEST(NativeBackends, TimeBudgetAndIterationLimitAreHonoured) {
  const Robot robot = builtin_robot("wam7r");
  const test::PaperRobot& paper = test::paper_robot("wam7r");
  const Objective objective(robot, paper.T_goal_computed);
  for (const char* name : kNative) {
    RunOptions options;
    options.tol_rot = 0.0;  // never converges: runs until a limit
    options.tol_pos = 0.0;
    options.max_iterations = 1000000;
    options.time_budget_ms = 0.0;
    EXPECT_EQ(make_backend(name)->solve(objective, paper.theta_in.at("in"), options).status,
              SolveStatus::kTimeLimit)
        << name;
    options.time_budget_ms.reset();
    options.max_iterations = 3;
    const SolveResult limited =
        make_backend(name)->solve(objective, paper.theta_in.at("in"), options);
    EXPECT_EQ(limited.status, SolveStatus::kIterationLimit) << name;
    EXPECT_EQ(limited.iterations, 3) << name;
  }
}

TEST(NativeBackends, UnreachableTargetGetsTheBestPoseAndAStatusSayingSo) {
  const Robot robot = builtin_robot("ur5");
  Eigen::Matrix4d far = robot.home();
  far.topRightCorner<3, 1>() = Eigen::Vector3d(5000, 0, 0);  // beyond UR5's reach
  for (const char* name : kNative) {
    const SolveResult result =
        make_backend(name)->solve(Objective(robot, far), robot.nominal_configuration());
    EXPECT_NE(result.status, SolveStatus::kConverged) << name;
    EXPECT_NE(result.status, SolveStatus::kInvalidInput) << name;
    EXPECT_TRUE(result.q.allFinite()) << name;
    // The arm stretches towards the target: within its reach of ~1 m of the base.
    EXPECT_LT(result.err_pos, 5000 - 500) << name;
  }
}

TEST(NativeBackends, TraceHasOneEntryPerIterationAndTheSeed) {
  const Robot robot = builtin_robot("ur5");
  const test::PaperRobot& paper = test::paper_robot("ur5");
  RunOptions options;
  options.record_trace = true;
  const SolveResult result = make_backend("niccd")->solve(Objective(robot, paper.T_goal_computed),
                                                          paper.theta_in.at("in2"), options);
  ASSERT_EQ(result.trace.size(), static_cast<std::size_t>(result.iterations) + 1);
  for (std::size_t k = 0; k < result.trace.size(); ++k) {
    EXPECT_EQ(result.trace[k].iteration, static_cast<int>(k));
    if (k > 0) {
      EXPECT_GE(result.trace[k].elapsed_us, result.trace[k - 1].elapsed_us);
      EXPECT_NE(result.trace[k].step, steps::kNone);
    }
  }
  EXPECT_DOUBLE_EQ(result.trace.back().err_pos, result.err_pos);
}

TEST(NativeBackends, ConcurrentSolvesMatchSerialOnes) {
  const Robot robot = builtin_robot("ur5");
  std::mt19937_64 rng(3);
  std::vector<Eigen::Matrix4d> targets;
  std::vector<Eigen::VectorXd> seeds;
  for (int k = 0; k < 40; ++k) {
    targets.push_back(forward_kinematics(robot, test::random_configuration(robot, rng)));
    seeds.push_back(test::random_configuration(robot, rng));
  }
  for (const char* name : kNative) {
    const auto backend = make_backend(name);  // one const backend shared by both threads
    auto run = [&](int first, int count, std::vector<Eigen::VectorXd>& out) {
      auto ws = backend->make_workspace(robot);
      SolveResult result;
      for (int k = first; k < first + count; ++k) {
        backend->solve(Objective(robot, targets[k]), seeds[k], RunOptions{}, *ws, result);
        out[static_cast<std::size_t>(k)] = result.q;
      }
    };
    std::vector<Eigen::VectorXd> serial(targets.size()), parallel(targets.size());
    run(0, 40, serial);
    std::thread a(run, 0, 20, std::ref(parallel));
    std::thread b(run, 20, 20, std::ref(parallel));
    a.join();
    b.join();
    for (std::size_t k = 0; k < targets.size(); ++k) {
      EXPECT_EQ(serial[k], parallel[k]) << name << " target " << k;
    }
  }
}

TEST(NativeBackends, NiccdAndLmDoNotDependOnTheLengthUnit) {
  const Robot mm = builtin_robot("ur5");
  const Robot m = mm.scaled(1e-3, "m");
  const test::PaperRobot& paper = test::paper_robot("ur5");
  Eigen::Matrix4d target_m = paper.T_goal_computed;
  target_m.topRightCorner<3, 1>() *= 1e-3;
  for (const char* name : {"niccd", "lm"}) {
    const auto backend = make_backend(name);
    const SolveResult in_mm =
        backend->solve(Objective(mm, paper.T_goal_computed), paper.theta_in.at("in1"));
    const SolveResult in_m = backend->solve(Objective(m, target_m), paper.theta_in.at("in1"));
    ASSERT_TRUE(in_mm.converged()) << name;
    ASSERT_TRUE(in_m.converged()) << name;
    EXPECT_EQ(in_mm.iterations, in_m.iterations) << name;
    EXPECT_LT((in_mm.q - in_m.q).norm(), 1e-6) << name;
  }
}

// Budget arithmetic: 0 is one step, a budget too long for the clock is none, NaN or negative is
// invalid input naming the option.
TEST(NativeBackends, ABudgetOfZeroIsOneStepAndAnEnormousOneIsNone) {
  const Robot robot = builtin_robot("wam7r");
  const test::PaperRobot& paper = test::paper_robot("wam7r");
  const Objective objective(robot, paper.T_goal_computed);
  for (const char* name : kNative) {
    const auto backend = make_backend(name);
    RunOptions options;
    options.time_budget_ms = 0.0;
    const SolveResult one = backend->solve(objective, paper.theta_in.at("in"), options);
    EXPECT_EQ(one.iterations, 1) << name << ": " << one.brief_report();
    EXPECT_EQ(one.status, SolveStatus::kTimeLimit) << name << ": " << one.brief_report();
    options.time_budget_ms = 1e300;
    const SolveResult none = backend->solve(objective, paper.theta_in.at("in"), options);
    options.time_budget_ms.reset();
    const SolveResult unbounded = backend->solve(objective, paper.theta_in.at("in"), options);
    EXPECT_EQ(none.status, unbounded.status) << name;
    EXPECT_EQ(none.iterations, unbounded.iterations) << name;
    for (const double bad : {std::nan(""), -1.0}) {
      options.time_budget_ms = bad;
      const SolveResult invalid = backend->solve(objective, paper.theta_in.at("in"), options);
      EXPECT_EQ(invalid.status, SolveStatus::kInvalidInput) << name;
      EXPECT_NE(invalid.message.find("time_budget_ms"), std::string::npos) << invalid.message;
    }
  }
}

}  // namespace
}  // namespace screwik
