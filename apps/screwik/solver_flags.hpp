// The command-line flags that fill SolverOptions, shared by `screwik solve` and `screwik compare`.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "screwik/robot.hpp"
#include "screwik/solver.hpp"

namespace screwik::cli {

// The solver used when --backend / --backends is not given: the one place in apps that names it.
// Chosen by measurement (README.md, "Backends"; standard tolerance, 5 ms budget, restarts): lm,
// with no fallback, reached 100 % on 1,000 UR5 and WAM7R targets and on 1,000 random 5–8-joint
// mixed chains with limits, at means of 15.5, 12.2 and 21.0 µs, 3.2–5.7 times faster than the
// next best (nlopt-lbfgs: 100 %, 100 %, 99.8 %); a fallback after lm (lm+nlopt-lbfgs) only
// slowed the mixed chains, as restarting lm from a new seed is cheaper than a second method.
// It is native, so every build has it.
std::string default_solver_chain();

struct SolverFlags {
  std::optional<double> tol_rot;
  std::optional<double> tol_pos;
  int max_iterations = SolveOptions{}.max_iterations;
  std::optional<double> time_budget_ms;
  std::optional<double> lambda;
  std::vector<std::string> settings;  // "key=value", passed to every backend of the chain
  int max_restarts = SolverOptions{}.max_restarts;
  std::uint64_t random_seed = SolverOptions{}.random_seed;

  // Adds --tol-rot, --tol-pos, --max-iterations, --time-budget-ms, --lambda, --set,
  // --max-restarts and --random-seed (`random_seed_help` says what else the seed drives).
  void add_to(CLI::App& command, const std::string& random_seed_help);

  // The options for `robot`, with `tol_rot` / `tol_pos` as given or else `default_rot` /
  // `default_pos`. Throws InputError for a malformed --set.
  SolverOptions options(double default_rot, std::optional<double> default_pos) const;
};

// "key=value" pairs. Throws InputError for an entry without '=' or with an empty key.
std::map<std::string, std::string> parse_settings(const std::vector<std::string>& entries);

// make_solver(chain), after checking that every backend of the chain accepts the settings and
// the robot, so a bad --set or an unsupported robot fails once, up front, with the backend's
// message.
Solver make_checked_solver(const std::string& chain, const Robot& robot,
                           const SolverOptions& options);

}  // namespace screwik::cli
