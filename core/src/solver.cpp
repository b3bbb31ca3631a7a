#include "screwik/solver.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include "screwik/configuration_sampler.hpp"
#include "screwik/error.hpp"
#include "screwik/joint_configuration.hpp"

namespace screwik {

namespace {

// The first and the smallest posture step: the largest joint move along the projected gradient,
// in the joint's own unit (radians for revolute joints).
constexpr double kFirstPostureStep = 0.1;
constexpr double kSmallestPostureStep = 1e-3;

// Preallocated distinct solutions per workspace: UR-type arms have up to 8, general 6R arms 16.
constexpr std::size_t kReservedSolutions = 16;

// How good a converged q is by `select` (larger is better); kClosest moves q to the
// representative nearest the seed first.
double score(Selection select, const Robot& robot, const Eigen::VectorXd& seed, Eigen::VectorXd& q,
             Workspace& kinematics) {
  switch (select) {
    case Selection::kClosest:
      nearest_turn(robot, q, seed);
      return -configuration_distance(robot, q, seed);
    case Selection::kManipulability:
      return jacobian_measures(robot, q, kinematics).manipulability;
    case Selection::kCondition:
      return jacobian_measures(robot, q, kinematics).inverse_condition;
    case Selection::kFirst:
      break;
  }
  return 0.0;
}

// Adds q to the workspace's distinct solutions unless one is within kSameSolutionDistance;
// returns whether it was new.
bool add_if_distinct(const Robot& robot, const SolveResult& attempt, Solver::Workspace& ws) {
  for (int s = 0; s < ws.solutions_found; ++s) {
    if (solution_distance(robot, ws.solutions[static_cast<std::size_t>(s)].q, attempt.q) <
        kSameSolutionDistance) {
      return false;
    }
  }
  if (static_cast<std::size_t>(ws.solutions_found) == ws.solutions.size()) {
    ws.solutions.emplace_back();
  }
  Solution& solution = ws.solutions[static_cast<std::size_t>(ws.solutions_found++)];
  solution.q = attempt.q;
  solution.err_rot = attempt.err_rot;
  solution.err_pos = attempt.err_pos;
  return true;
}

}  // namespace

Solver::Solver(std::vector<std::shared_ptr<const Backend>> chain) : chain_(std::move(chain)) {
  if (chain_.empty()) throw InputError("a solver needs at least one backend");
  for (const auto& backend : chain_) {
    if (!backend) throw InputError("a solver's chain holds a null backend");
  }
}

std::string Solver::name() const {
  std::string out;
  for (const auto& backend : chain_) {
    if (!out.empty()) out += '+';
    out += backend->name();
  }
  return out;
}

std::unique_ptr<Solver::Workspace> Solver::make_workspace(const Robot& robot) const {
  auto ws = std::make_unique<Workspace>();
  for (const auto& backend : chain_) ws->backends.push_back(backend->make_workspace(robot));
  ws->seed.resize(robot.dof());
  ws->solutions.resize(kReservedSolutions, Solution{Eigen::VectorXd::Zero(robot.dof()), 0.0, 0.0});
  ws->kinematics.emplace(robot);
  ws->posture.emplace(robot);
  return ws;
}

void Solver::solve(const Objective& objective, const Eigen::VectorXd& seed,
                   const SolverOptions& options, Workspace& ws, SolveResult& result) const {
  search(objective, seed, options, false, ws, result);
  improve_posture(objective, options, ws, result);
}

void Solver::solve_all(const Objective& objective, const Eigen::VectorXd& seed,
                       const SolverOptions& options, Workspace& ws, SolveResult& result) const {
  search(objective, seed, options, true, ws, result);
  improve_posture(objective, options, ws, result);
}

void Solver::improve_posture(const Objective& objective, const SolverOptions& options,
                             Workspace& ws, SolveResult& result) const {
  const PostureKind kind = options.posture.kind;
  if (kind == PostureKind::kNone || !result.converged()) return;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const double searched_us = result.elapsed_us;
  const auto elapsed_us = [&] {
    return searched_us + std::chrono::duration<double, std::micro>(Clock::now() - start).count();
  };
  const Robot& robot = objective.robot();
  const std::optional<double>& budget = options.time_budget_ms;
  const bool bounded = budget && *budget <= kLongestBudgetMs;
  PostureWorkspace& posture = *ws.posture;
  posture.prepare(robot, options.posture);
  double cost = posture.cost(robot, kind, result.q);
  double step = kFirstPostureStep;
  for (int s = 0; s < options.posture.max_steps && step >= kSmallestPostureStep; ++s) {
    if (bounded && elapsed_us() >= 1e3 * *budget) break;
    if (!posture.descend(robot, kind, result.q)) break;
    posture.trial = result.q;
    posture.trial += (step / posture.direction.cwiseAbs().maxCoeff()) * posture.direction;
    for (int j = 0; j < robot.dof(); ++j) {
      const Joint& joint = robot.joint(j);
      if (joint.has_limits)
        posture.trial[j] = std::clamp(posture.trial[j], joint.lower, joint.upper);
    }
    bool converged = false;
    for (std::size_t b = 0; b < chain_.size() && !converged; ++b) {
      if (bounded) {
        ws.run.time_budget_ms = std::max(*budget - 1e-3 * elapsed_us(), 0.0);
      } else {
        ws.run.time_budget_ms.reset();
      }
      chain_[b]->solve(objective, posture.trial, ws.run, *ws.backends[b], ws.attempt);
      result.iterations += ws.attempt.iterations;
      converged = ws.attempt.converged();
    }
    nearest_turn(robot, ws.attempt.q, result.q);
    const double attempt_cost = converged ? posture.cost(robot, kind, ws.attempt.q) : cost;
    if (converged && attempt_cost < cost) {
      result.q = ws.attempt.q;
      result.f = ws.attempt.f;
      result.err_rot = ws.attempt.err_rot;
      result.err_pos = ws.attempt.err_pos;
      cost = attempt_cost;
      ++result.posture_steps;
      step = std::min(2.0 * step, kFirstPostureStep);
    } else {
      step *= 0.5;
    }
  }
  result.elapsed_us = elapsed_us();
}

std::vector<Solution> Solver::solve_all(const Objective& objective, const Eigen::VectorXd& seed,
                                        const SolverOptions& options) const {
  auto ws = make_workspace(objective.robot());
  SolveResult result;
  solve_all(objective, seed, options, *ws, result);
  const std::span<const Solution> found = ws->found_solutions();
  return {found.begin(), found.end()};
}

void Solver::search(const Objective& objective, const Eigen::VectorXd& seed,
                    const SolverOptions& options, bool search_all, Workspace& ws,
                    SolveResult& result) const {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  if (ws.backends.size() != chain_.size() || !ws.kinematics) {
    result = SolveResult();
    result.backend = name();
    result.message = "the workspace was not made by solver '" + name() + "'";
    return;
  }
  const auto elapsed_ms = [&] {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  };
  const Robot& robot = objective.robot();
  result.posture_steps = 0;
  if (options.posture.kind != PostureKind::kNone) {
    std::string problem = posture_problem(robot, options.posture);
    if (!problem.empty()) {
      result = SolveResult();
      result.q = Eigen::VectorXd::Constant(robot.dof(), std::numeric_limits<double>::quiet_NaN());
      result.backend = name();
      result.message = std::move(problem);
      return;
    }
  }
  const Selection select = options.select;
  // Every criterion but first, and solve_all, go on after a solution converges.
  const bool searching = search_all || select != Selection::kFirst;
  std::optional<double> budget = options.time_budget_ms;
  if (searching && !budget) budget = kDefaultSearchBudgetMs;
  // Each run gets what is left of the budget; the other options are the caller's.
  RunOptions& run = ws.run;
  run = options.run_options();
  ws.solutions_found = 0;

  ConfigurationSampler sampler(options.random_seed);
  double best_f = std::numeric_limits<double>::infinity();
  double best_score = -std::numeric_limits<double>::infinity();
  bool have_result = false;
  bool have_solution = false;
  int iterations = 0;
  int restarts_made = 0;
  bool out_of_time = false;
  const int restarts = std::max(0, options.max_restarts);
  const auto finish = [&] {
    result.iterations = iterations;
    result.restarts = restarts_made;
    result.elapsed_us = 1e3 * elapsed_ms();
    result.selected_by = select;
    result.solutions_seen = searching ? ws.solutions_found : (have_solution ? 1 : 0);
  };
  for (int restart = 0; restart <= restarts && !out_of_time; ++restart) {
    if (restart == 0) {
      ws.seed = seed;
    } else {
      sampler.sample(robot, ws.seed);
      restarts_made = restart;
    }
    for (std::size_t b = 0; b < chain_.size(); ++b) {
      if (budget) {
        const double left = *budget - elapsed_ms();
        if (left <= 0.0 && have_result) {
          out_of_time = true;
          break;
        }
        run.time_budget_ms = std::max(left, 0.0);
      } else {
        run.time_budget_ms.reset();
      }
      chain_[b]->solve(objective, ws.seed, run, *ws.backends[b], ws.attempt);
      iterations += ws.attempt.iterations;
      if (ws.attempt.status == SolveStatus::kInvalidInput) {
        result = ws.attempt;
        result.elapsed_us = 1e3 * elapsed_ms();
        return;
      }
      if (ws.attempt.converged()) {
        if (!searching) {
          result = ws.attempt;
          result.restart = restart;
          have_solution = true;
          finish();
          return;
        }
        // A solution met before adds nothing; a new one replaces the best if it scores higher.
        if (add_if_distinct(robot, ws.attempt, ws)) {
          const double attempt_score = score(select, robot, seed, ws.attempt.q, *ws.kinematics);
          if (!have_solution || attempt_score > best_score) {
            result = ws.attempt;
            result.restart = restart;
            best_score = attempt_score;
            have_solution = true;
            have_result = true;
          }
        }
        break;  // the chain stops at the backend that converged; on to the next restart
      }
      if (!have_solution && (!have_result || ws.attempt.f < best_f)) {
        result = ws.attempt;
        result.restart = restart;
        best_f = ws.attempt.f;
        have_result = true;
      }
      if (ws.attempt.status == SolveStatus::kTimeLimit) {
        out_of_time = true;
        break;
      }
    }
  }
  finish();
  if (!have_solution && (out_of_time || (budget && elapsed_ms() >= *budget))) {
    result.status = SolveStatus::kTimeLimit;
    result.message = "time budget spent without reaching the tolerances";
  }
}

SolveResult Solver::solve(const Objective& objective, const Eigen::VectorXd& seed,
                          const SolverOptions& options) const {
  auto ws = make_workspace(objective.robot());
  SolveResult result;
  solve(objective, seed, options, *ws, result);
  return result;
}

}  // namespace screwik
