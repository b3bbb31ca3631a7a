#include "solver_flags.hpp"

#include "screwik/backends.hpp"
#include "screwik/error.hpp"

namespace screwik::cli {

std::string default_solver_chain() { return "lm"; }

void SolverFlags::add_to(CLI::App& command, const std::string& random_seed_help) {
  command.add_option("--tol-rot", tol_rot, "bound on Err_R = ||R - R_e||_F (eq. 77)")
      ->check(CLI::NonNegativeNumber);
  command.add_option("--tol-pos", tol_pos, "bound on Err_P = ||P - P_e|| (eq. 77), model units")
      ->check(CLI::NonNegativeNumber);
  command.add_option("--max-iterations", max_iterations, "iteration limit of each backend run")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command
      .add_option("--time-budget-ms", time_budget_ms,
                  "wall-clock budget of one solve (chain and restarts together), ms")
      ->check(CLI::PositiveNumber);
  command.add_option("--lambda", lambda, "λ of eq. 22 (default: the robot's, eq. 75)")
      ->check(CLI::PositiveNumber);
  command.add_option("--set", settings, "backend setting key=value (repeatable)");
  command
      .add_option("--max-restarts", max_restarts,
                  "random restarts after the chain fails from the seed")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command.add_option("--random-seed", random_seed, random_seed_help)->capture_default_str();
}

SolverOptions SolverFlags::options(double default_rot, std::optional<double> default_pos) const {
  SolverOptions options;
  options.solve.tol_rot = tol_rot.value_or(default_rot);
  options.solve.tol_pos = tol_pos ? tol_pos : default_pos;
  options.solve.max_iterations = max_iterations;
  options.solve.time_budget_ms = time_budget_ms;
  options.solve.lambda = lambda;
  options.solve.settings = parse_settings(settings);
  options.max_restarts = max_restarts;
  options.random_seed = random_seed;
  return options;
}

std::map<std::string, std::string> parse_settings(const std::vector<std::string>& entries) {
  std::map<std::string, std::string> settings;
  for (const std::string& entry : entries) {
    const std::size_t equals = entry.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw InputError("--set takes key=value, got '" + entry + "'");
    }
    settings[entry.substr(0, equals)] = entry.substr(equals + 1);
  }
  return settings;
}

Solver make_checked_solver(const std::string& chain, const Robot& robot,
                           const SolverOptions& options) {
  Solver solver = make_solver(chain);
  for (const auto& backend : solver.chain()) {
    backend->check_robot(robot);
    backend->check_settings(options.solve.settings);
  }
  return solver;
}

}  // namespace screwik::cli
