// Reachable targets for a comparison (the benchmark protocol, docs/benchmark.md): T = FK(Θ_goal)
// with Θ_goal drawn uniformly within the joint limits by ConfigurationSampler, and the initial
// guesses that go with them.
#pragma once

#include <cstdint>
#include <vector>

#include "screwik/robot.hpp"
#include "screwik/target.hpp"

namespace screwik {

// Where a target's initial guess comes from: the nominal configuration (the middle of the
// limits, TRAC-IK's choice) or a configuration drawn within the limits.
enum class InitialGuess { kNominal, kRandom };

// `count` targets FK(Θ_goal), each with its seed. The goals (and, for kRandom, the seeds: goal 1,
// seed 1, goal 2, …) come from one ConfigurationSampler(random_seed), so the same `random_seed`
// gives the same targets and seeds on every platform.
std::vector<Target> random_targets(const Robot& robot, int count, std::uint64_t random_seed,
                                   InitialGuess guess);

// Fills every missing seed (a targets file's seeds are optional) according to `guess`, the random
// ones from ConfigurationSampler(random_seed) in target order.
void fill_missing_seeds(const Robot& robot, std::vector<Target>& targets, std::uint64_t random_seed,
                        InitialGuess guess);

// The seed of the Solver's restarts in a comparison seeded by `random_seed`. It must differ from
// the targets' stream: restart k of a Solver seeded with `random_seed` itself would start from the
// k-th configuration of that stream, which is a target's Θ_goal.
std::uint64_t restart_seed(std::uint64_t random_seed);

}  // namespace screwik
