// The command-line flags that fill SolverOptions and the backends' settings, shared by
// `screwik solve`, `screwik compare` and `screwik trajectory`.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "screwik/backend_options.hpp"
#include "screwik/robot.hpp"
#include "screwik/solver.hpp"

namespace screwik::cli {

// Checks an unsigned integer written without a sign (CLI11 reads "-1" into an unsigned as
// 2^64 − 1).
const CLI::Validator& unsigned_integer();

// A flag's validator by the options type's own rule: the text read as a number (an int for
// `Field` int, within its range), set into a default-constructed `Options` by `set`, and judged
// by Options::problem() — so the CLI accepts exactly what the library and Python accept.
template <class Options, class Field, class Set>
CLI::Validator options_rule(Set set) {
  return CLI::Validator(
      [set](const std::string& text) -> std::string {
        Field value{};
        if (!CLI::detail::lexical_cast(text, value)) {
          return std::string("must be ") + (std::is_integral_v<Field> ? "an integer" : "a number") +
                 " within the range of its type, got " + text;
        }
        Options options;
        set(options, value);
        return options.problem();
      },
      std::is_integral_v<Field> ? "INT" : "NUMBER");
}

// Each flag's default is SolverOptions{}'s; a command with its own protocol sets the fields
// before add_to, so that --help shows them.
struct SolverFlags {
  std::optional<double> tol_rot;
  std::optional<double> tol_angle;  // radians; excludes tol_rot
  std::optional<double> tol_pos;
  int max_iterations = SolverOptions{}.max_iterations;
  std::optional<double> time_budget_ms;
  std::optional<double> lambda;
  // The --set entries as given: "key=value" for every backend of the chain, "backend.key=value"
  // for that backend only.
  std::vector<std::string> settings;
  int max_restarts = SolverOptions{}.max_restarts;
  std::uint64_t random_seed = SolverOptions{}.random_seed;
  std::string select = to_string(SolverOptions{}.select);

  // --tol-rot as given, or --tol-angle as the Err_R of that angle, or nullopt.
  std::optional<double> rotation_tolerance() const;

  // Adds --tol-rot, --tol-angle, --tol-pos, --max-iterations, --time-budget-ms, --lambda, --set,
  // --max-restarts, --random-seed and --select (`random_seed_help` says what else the seed drives).
  void add_to(CLI::App& command, const std::string& random_seed_help);

  // The options of the solve, with `tol_rot` / `tol_pos` as given or else `default_rot` /
  // `default_pos`.
  SolverOptions options(double default_rot, std::optional<double> default_pos) const;

  // The --set entries by key, for make_solver. Throws InputError for an entry without '=' or with
  // an empty key.
  BackendSettings backend_settings() const;
};

// make_solver(chain, settings), then check_robot on every backend of the chain, so that a bad
// --set or an unsupported robot fails once, up front, with the backend's message.
Solver make_checked_solver(const std::string& chain, const Robot& robot,
                           const BackendSettings& settings);

// For several chains run side by side (`screwik compare`): the settings of each chain, the
// unscoped ones and those scoped to a backend the chain has, so that "lm.key=value" tunes lm
// wherever it runs. Throws InputError for a setting scoped to a backend that no chain has.
std::vector<BackendSettings> settings_per_chain(const BackendSettings& settings,
                                                const std::vector<std::string>& chains);

}  // namespace screwik::cli
