// Random reachable targets: FK of configurations from ConfigurationSampler's stream, their seeds,
// the seeds filled in for a targets file, and the restarts' seed.
#include "screwik/random_targets.hpp"

#include <gtest/gtest.h>

#include <random>

#include "screwik/configuration_sampler.hpp"
#include "screwik/model_file.hpp"
#include "screwik/verification.hpp"

namespace screwik {
namespace {

TEST(RandomTargets, RandomGuessesAlternateWithTheGoalsOfOneStream) {
  const Robot robot = builtin_robot("ur5");
  const std::vector<Target> targets = random_targets(robot, 5, 42, InitialGuess::kRandom);
  ASSERT_EQ(targets.size(), 5u);
  ConfigurationSampler sampler(42);
  for (const Target& target : targets) {
    const Eigen::VectorXd goal = sampler.sample(robot);
    const Eigen::VectorXd seed = sampler.sample(robot);
    EXPECT_TRUE(verify(robot, target.pose, goal, {1e-12, 1e-9}).reached());
    ASSERT_TRUE(target.seed.has_value());
    EXPECT_EQ(*target.seed, seed);
  }
}

TEST(RandomTargets, NominalGuessesLeaveTheStreamToTheGoals) {
  const Robot robot = builtin_robot("3p");
  const std::vector<Target> targets = random_targets(robot, 4, 7, InitialGuess::kNominal);
  ConfigurationSampler sampler(7);
  for (const Target& target : targets) {
    const Eigen::VectorXd goal = sampler.sample(robot);
    EXPECT_TRUE(robot.within_limits(goal));
    // 3P: the tool is at home (400, 400, 400) + (d3, d2, d1), not rotated.
    EXPECT_NEAR(target.pose(0, 3), 400.0 + goal[2], 1e-9);
    EXPECT_NEAR(target.pose(1, 3), 400.0 + goal[1], 1e-9);
    EXPECT_NEAR(target.pose(2, 3), 400.0 + goal[0], 1e-9);
    EXPECT_TRUE((target.pose.topLeftCorner<3, 3>().isIdentity(1e-12)));
    EXPECT_EQ(*target.seed, robot.nominal_configuration());
  }
}

TEST(RandomTargets, SameSeedSameTargetsOtherSeedOtherTargets) {
  const Robot robot = builtin_robot("stanford");
  const std::vector<Target> a = random_targets(robot, 3, 1, InitialGuess::kRandom);
  const std::vector<Target> b = random_targets(robot, 3, 1, InitialGuess::kRandom);
  const std::vector<Target> c = random_targets(robot, 3, 2, InitialGuess::kRandom);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].pose, b[k].pose);
    EXPECT_EQ(*a[k].seed, *b[k].seed);
    EXPECT_NE(a[k].pose, c[k].pose);
  }
  EXPECT_TRUE(random_targets(robot, 0, 1, InitialGuess::kRandom).empty());
}

TEST(RandomTargets, FillMissingSeedsKeepsGivenOnesAndFillsTheRestInOrder) {
  const Robot robot = builtin_robot("ur5");
  const Eigen::VectorXd given = Eigen::VectorXd::Constant(robot.dof(), 0.25);
  std::vector<Target> targets(3, Target{Eigen::Matrix4d::Identity(), std::nullopt});
  targets[1].seed = given;
  fill_missing_seeds(robot, targets, 9, InitialGuess::kRandom);
  ConfigurationSampler sampler(9);
  EXPECT_EQ(*targets[0].seed, sampler.sample(robot));
  EXPECT_EQ(*targets[1].seed, given);
  EXPECT_EQ(*targets[2].seed, sampler.sample(robot));

  std::vector<Target> nominal(2, Target{Eigen::Matrix4d::Identity(), std::nullopt});
  fill_missing_seeds(robot, nominal, 9, InitialGuess::kNominal);
  for (const Target& target : nominal) EXPECT_EQ(*target.seed, robot.nominal_configuration());
}

TEST(RandomTargets, RestartSeedIsTheFirstOutputOfMt19937_64) {
  EXPECT_EQ(restart_seed(1), std::mt19937_64(1)());
  EXPECT_EQ(restart_seed(12345), std::mt19937_64(12345)());
  EXPECT_NE(restart_seed(1), 1u);
  // The restarts' first configuration is not the first target's goal.
  const Robot robot = builtin_robot("ur5");
  EXPECT_NE(ConfigurationSampler(restart_seed(1)).sample(robot),
            ConfigurationSampler(1).sample(robot));
}

}  // namespace
}  // namespace screwik
