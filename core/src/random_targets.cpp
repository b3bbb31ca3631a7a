#include "screwik/random_targets.hpp"

#include <random>

#include "screwik/configuration_sampler.hpp"
#include "screwik/product_of_exponentials.hpp"
#include "screwik/workspace.hpp"

namespace screwik {
namespace {

Eigen::VectorXd initial_guess(const Robot& robot, ConfigurationSampler& sampler,
                              InitialGuess guess) {
  return guess == InitialGuess::kNominal ? robot.nominal_configuration() : sampler.sample(robot);
}

}  // namespace

std::vector<Target> random_targets(const Robot& robot, int count, std::uint64_t random_seed,
                                   InitialGuess guess) {
  ConfigurationSampler sampler(random_seed);
  Workspace ws(robot);
  std::vector<Target> targets;
  targets.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const Eigen::VectorXd goal = sampler.sample(robot);
    targets.push_back(
        {forward_kinematics(robot, goal, ws), initial_guess(robot, sampler, guess), std::nullopt});
  }
  return targets;
}

void fill_missing_seeds(const Robot& robot, std::vector<Target>& targets, std::uint64_t random_seed,
                        InitialGuess guess) {
  ConfigurationSampler sampler(random_seed);
  for (Target& target : targets) {
    if (!target.seed) target.seed = initial_guess(robot, sampler, guess);
  }
}

// std::mt19937_64 is specified exactly by the standard, so this is the same everywhere; its first
// output is unrelated to the SplitMix64 stream that ConfigurationSampler(random_seed) walks.
std::uint64_t restart_seed(std::uint64_t random_seed) { return std::mt19937_64(random_seed)(); }

}  // namespace screwik
