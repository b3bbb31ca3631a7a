#include "solver_flags.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "screwik/backends.hpp"
#include "screwik/error.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/selection.hpp"

namespace screwik::cli {
namespace {

// The rule of a SolverOptions field, for its flag.
template <class Field, class Set>
CLI::Validator rule(Set set) {
  return options_rule<SolverOptions, Field>(set);
}

}  // namespace

const CLI::Validator& unsigned_integer() {
  static const CLI::Validator validator(
      [](const std::string& text) -> std::string {
        const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
          return c >= '0' && c <= '9';
        });
        return digits ? std::string() : "must be an integer >= 0, got " + text;
      },
      "UINT");
  return validator;
}

void SolverFlags::add_to(CLI::App& command, const std::string& random_seed_help) {
  CLI::Option* rot =
      command.add_option("--tol-rot", tol_rot, "bound on Err_R = ||R - R_e||_F (eq. 77)")
          ->check(rule<double>([](SolverOptions& o, double v) { o.tol_rot = v; }));
  command
      .add_option("--tol-angle", tol_angle,
                  "bound on the rotation angle between R and R_e in radians, instead of --tol-rot "
                  "(Err_R = 2 sqrt(2) sin(angle/2), about sqrt(2) x the angle)")
      ->check(
          // A non-finite angle is judged as itself: rotation_error_of_angle would clamp it.
          rule<double>([](SolverOptions& o, double v) {
            o.tol_rot = std::isfinite(v) ? rotation_error_of_angle(v) : v;
          }))
      ->excludes(rot);
  command.add_option("--tol-pos", tol_pos, "bound on Err_P = ||P - P_e|| (eq. 77), model units")
      ->check(rule<double>([](SolverOptions& o, double v) { o.tol_pos = v; }));
  command.add_option("--max-iterations", max_iterations, "iteration limit of each backend run")
      ->check(rule<int>([](SolverOptions& o, int v) { o.max_iterations = v; }))
      ->capture_default_str();
  command
      .add_option("--time-budget-ms", time_budget_ms,
                  "wall-clock budget of one solve (chain, restarts and posture together), ms; 0: "
                  "one step, inf: none")
      ->check(rule<double>([](SolverOptions& o, double v) { o.time_budget_ms = v; }));
  command.add_option("--lambda", lambda, "λ of eq. 22 (default: the robot's, eq. 75)")
      ->check(rule<double>([](SolverOptions& o, double v) { o.lambda = v; }));
  command.add_option("--set", settings,
                     "backend setting key=value, for every backend of the chain, or "
                     "backend.key=value, for that backend only (repeatable)");
  command
      .add_option("--max-restarts", max_restarts,
                  "random restarts after the chain fails from the seed")
      ->check(rule<int>([](SolverOptions& o, int v) { o.max_restarts = v; }))
      ->capture_default_str();
  command.add_option("--random-seed", random_seed, random_seed_help)
      ->check(unsigned_integer())
      ->capture_default_str();
  std::ostringstream default_budget;
  default_budget << kDefaultSearchBudgetMs;
  command
      .add_option("--select", select,
                  "which converged solution: first (stop there), or the best of the distinct "
                  "ones found within the budget (without --time-budget-ms: " +
                      default_budget.str() +
                      " ms) or the restarts: closest (to the seed), manipulability, condition")
      ->check(CLI::IsMember(selection_names()))
      ->capture_default_str();
}

std::optional<double> SolverFlags::rotation_tolerance() const {
  if (tol_angle) return rotation_error_of_angle(*tol_angle);
  return tol_rot;
}

SolverOptions SolverFlags::options(double default_rot, std::optional<double> default_pos) const {
  SolverOptions options;
  options.tol_rot = rotation_tolerance().value_or(default_rot);
  options.tol_pos = tol_pos ? tol_pos : default_pos;
  options.max_iterations = max_iterations;
  options.time_budget_ms = time_budget_ms;
  options.lambda = lambda;
  options.max_restarts = max_restarts;
  options.random_seed = random_seed;
  options.select = parse_selection(select).value_or(Selection::kFirst);
  return options;
}

BackendSettings SolverFlags::backend_settings() const {
  BackendSettings parsed;
  for (const std::string& entry : settings) {
    const std::size_t equals = entry.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw InputError("--set takes key=value, got '" + entry + "'");
    }
    parsed[entry.substr(0, equals)] = entry.substr(equals + 1);
  }
  return parsed;
}

Solver make_checked_solver(const std::string& chain, const Robot& robot,
                           const BackendSettings& settings) {
  Solver solver = make_solver(chain, settings);
  for (const auto& backend : solver.chain()) backend->check_robot(robot);
  return solver;
}

std::vector<BackendSettings> settings_per_chain(const BackendSettings& settings,
                                                const std::vector<std::string>& chains) {
  std::vector<std::vector<std::string>> backends;
  for (const std::string& chain : chains) backends.push_back(chain_names(chain));
  std::vector<BackendSettings> per_chain(chains.size());
  for (const auto& [key, value] : settings) {
    const std::size_t dot = key.find('.');
    bool used = false;
    for (std::size_t c = 0; c < chains.size(); ++c) {
      const bool meant = dot == std::string::npos ||
                         std::find(backends[c].begin(), backends[c].end(), key.substr(0, dot)) !=
                             backends[c].end();
      if (meant) per_chain[c][key] = value;
      used = used || meant;
    }
    if (!used) {
      throw InputError("setting '" + key + "' is scoped to backend '" + key.substr(0, dot) +
                       "', which none of the compared chains has");
    }
  }
  return per_chain;
}

}  // namespace screwik::cli
