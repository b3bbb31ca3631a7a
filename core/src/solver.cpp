#include "screwik/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "screwik/configuration_sampler.hpp"
#include "screwik/error.hpp"
#include "screwik/joint_configuration.hpp"
#include "screwik/option_check.hpp"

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
double score(Selection select, const Robot& robot, const Eigen::Ref<const Eigen::VectorXd>& seed,
             Eigen::VectorXd& q, Workspace& kinematics) {
  switch (select) {
    case Selection::kClosest:
      nearest_turn(robot, q, seed);
      return -configuration_distance(robot, q, seed);
    case Selection::kManipulability:
      return jacobian_measures(robot, q, kinematics).manipulability;
    case Selection::kCondition:
      return jacobian_measures(robot, q, kinematics).inverse_condition;
    case Selection::kFirst:
    case Selection::kCustom:  // ranked by the cost hook instead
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

// Whether a converged q is a solution: within the consistency limits around the caller's seed
// (q's full-turn joints moved toward it by whole turns first) and accepted. Counts the refusals;
// the limits are tested first, so that accept (a planner's collision check, say) runs only on
// candidates that could be kept.
bool admit(const Robot& robot, const SolverOptions& options, const SearchHooks& hooks,
           const Eigen::Ref<const Eigen::VectorXd>& seed, Eigen::VectorXd& q, int& by_limits,
           int& by_accept) {
  const Eigen::VectorXd& limits = options.consistency_limits;
  if (limits.size() != 0) {
    nearest_turn(robot, q, seed);
    for (int j = 0; j < robot.dof(); ++j) {
      double difference = q[j] - seed[j];
      if (robot.joint(j).is_continuous()) difference = wrap_angle(difference);
      if (!(std::abs(difference) <= limits[j])) {
        ++by_limits;
        return false;
      }
    }
  }
  if (hooks.accept && !hooks.accept(q)) {
    ++by_accept;
    return false;
  }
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

void Solver::solve(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                   const SolverOptions& options, const SearchHooks& hooks, Workspace& ws,
                   SolveResult& result) const {
  solve_until(objective, seed, options, hooks, false, Deadline(), ws, result);
}

void Solver::solve(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                   const SolverOptions& options, Workspace& ws, SolveResult& result) const {
  solve_until(objective, seed, options, SearchHooks(), false, Deadline(), ws, result);
}

void Solver::solve(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                   const SolverOptions& options, const SearchHooks& hooks, const Deadline& deadline,
                   Workspace& ws, SolveResult& result) const {
  solve_until(objective, seed, options, hooks, false, deadline, ws, result);
}

void Solver::solve_all(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                       const SolverOptions& options, const SearchHooks& hooks, Workspace& ws,
                       SolveResult& result) const {
  solve_until(objective, seed, options, hooks, true, Deadline(), ws, result);
}

void Solver::solve_all(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                       const SolverOptions& options, Workspace& ws, SolveResult& result) const {
  solve_until(objective, seed, options, SearchHooks(), true, Deadline(), ws, result);
}

std::optional<double> solve_budget_ms(const SolverOptions& options, bool search) {
  if (options.time_budget_ms) return options.time_budget_ms;
  if (search) return kDefaultSearchBudgetMs;
  return std::nullopt;
}

std::string SolverOptions::problem() const {
  return OptionCheck()
      .include(RunOptions::problem())
      .require_if_set(lambda, lambda && is_finite_positive(*lambda), "lambda",
                      "a finite number > 0")
      .require(max_restarts >= 0, "max_restarts", "an integer >= 0", max_restarts)
      .include(posture.problem())
      .problem();
}

void Solver::solve_until(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                         const SolverOptions& options, const SearchHooks& hooks, bool search_all,
                         const Deadline& deadline, Workspace& ws, SolveResult& result) const {
  const Deadline::Clock::time_point start = Deadline::Clock::now();
  const Robot& robot = objective.robot();
  const auto invalid = [&](std::string message) {
    result = SolveResult();
    result.q = Eigen::VectorXd::Constant(robot.dof(), std::numeric_limits<double>::quiet_NaN());
    result.f = result.err_rot = result.err_pos = result.err_angle =
        std::numeric_limits<double>::quiet_NaN();
    result.goal_label = to_string(objective.goal().kind());
    result.backend = name();
    result.message = std::move(message);
  };
  if (ws.backends.size() != chain_.size() || !ws.kinematics) {
    invalid("the workspace was not made by solver '" + name() + "'");
    return;
  }
  std::string problem = options.problem();
  if (problem.empty() && options.posture.kind != PostureKind::kNone) {
    problem = posture_problem(robot, options.posture);
  }
  if (problem.empty()) problem = consistency_limits_problem(robot, options.consistency_limits);
  if (problem.empty() && options.select == Selection::kCustom && !hooks.cost) {
    problem = "the selection 'custom' is the least of a cost hook (SearchHooks::cost); none given";
  }
  if (!problem.empty()) {
    invalid(std::move(problem));
    return;
  }
  const bool searching = search_all || hooks.cost || options.select != Selection::kFirst;
  const std::optional<double> budget = solve_budget_ms(options, searching);
  const Deadline until = Deadline::earlier(deadline, Deadline::after(start, budget));
  // The one objective of every run of this solve: the caller's, or a copy with the λ override.
  std::optional<Objective> with_lambda;
  if (options.lambda) with_lambda.emplace(objective.with_lambda(*options.lambda));
  const Objective& used = with_lambda ? *with_lambda : objective;
  search(used, seed, options, hooks, search_all, until, ws, result);
  if (options.posture.kind == PostureKind::kNone) return;
  // A solve without a budget of its own (first, no time_budget_ms) gives its posture phase the
  // search default, from when the phase starts.
  const Deadline posture_until =
      budget ? until
             : Deadline::earlier(deadline,
                                 Deadline::after(Deadline::Clock::now(), kDefaultSearchBudgetMs));
  improve_posture(used, seed, options, hooks, posture_until, ws, result);
}

void Solver::improve_posture(const Objective& objective,
                             const Eigen::Ref<const Eigen::VectorXd>& seed,
                             const SolverOptions& options, const SearchHooks& hooks,
                             const Deadline& deadline, Workspace& ws, SolveResult& result) const {
  const PostureKind kind = options.posture.kind;
  if (kind == PostureKind::kNone || !result.converged()) return;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const double searched_us = result.elapsed_us;
  const auto elapsed_us = [&] {
    return searched_us + std::chrono::duration<double, std::micro>(Clock::now() - start).count();
  };
  const Robot& robot = objective.robot();
  PostureWorkspace& posture = *ws.posture;
  posture.prepare(robot, options.posture);
  double cost = posture.cost(robot, kind, result.q);
  double step = kFirstPostureStep;
  for (int s = 0; s < options.posture.max_steps && step >= kSmallestPostureStep; ++s) {
    if (deadline.passed() || options.stop.stop_requested()) break;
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
      chain_[b]->solve(objective, posture.trial, options, deadline, *ws.backends[b], ws.attempt);
      result.iterations += ws.attempt.iterations;
      converged = ws.attempt.converged();
    }
    nearest_turn(robot, ws.attempt.q, result.q);
    // A step is kept only as a solution: within the consistency limits and accepted.
    converged = converged && admit(robot, options, hooks, seed, ws.attempt.q,
                                   result.rejected_by_limits, result.rejected_by_accept);
    const double attempt_cost = converged ? posture.cost(robot, kind, ws.attempt.q) : cost;
    if (converged && attempt_cost < cost) {
      result.q = ws.attempt.q;
      result.f = ws.attempt.f;
      result.err_rot = ws.attempt.err_rot;
      result.err_pos = ws.attempt.err_pos;
      result.err_angle = ws.attempt.err_angle;
      cost = attempt_cost;
      ++result.posture_steps;
      step = std::min(2.0 * step, kFirstPostureStep);
    } else {
      step *= 0.5;
    }
  }
  result.elapsed_us = elapsed_us();
}

std::vector<Solution> Solver::solve_all(const Objective& objective,
                                        const Eigen::Ref<const Eigen::VectorXd>& seed,
                                        const SolverOptions& options,
                                        const SearchHooks& hooks) const {
  auto ws = make_workspace(objective.robot());
  SolveResult result;
  solve_all(objective, seed, options, hooks, *ws, result);
  const std::span<const Solution> found = ws->found_solutions();
  return {found.begin(), found.end()};
}

void Solver::search(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                    const SolverOptions& options, const SearchHooks& hooks, bool search_all,
                    const Deadline& deadline, Workspace& ws, SolveResult& result) const {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const auto elapsed_ms = [&] {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  };
  const Robot& robot = objective.robot();
  result.posture_steps = 0;
  result.rejected_by_accept = result.rejected_by_limits = 0;
  // A cost replaces the caller's selection, and searches as the other selections do.
  const Selection select = hooks.cost ? Selection::kCustom : options.select;
  // Every criterion but first, and solve_all, go on after a solution converges.
  const bool searching = search_all || select != Selection::kFirst;
  ws.solutions_found = 0;
  const bool limited = options.consistency_limits.size() != 0;

  ConfigurationSampler sampler(options.random_seed);
  double best_f = std::numeric_limits<double>::infinity();
  double best_score = -std::numeric_limits<double>::infinity();
  bool have_result = false;
  bool have_solution = false;
  int iterations = 0;
  int restarts_made = 0;
  int rejected_by_accept = 0, rejected_by_limits = 0;
  bool out_of_time = false;
  bool stopped = false;  // by options.stop
  bool ended = false;    // by hooks.on_solution
  const int restarts = std::max(0, options.max_restarts);
  const auto finish = [&] {
    result.iterations = iterations;
    result.restarts = restarts_made;
    result.elapsed_us = 1e3 * elapsed_ms();
    result.selected_by = select;
    result.solutions_seen = searching ? ws.solutions_found : (have_solution ? 1 : 0);
    result.rejected_by_accept = rejected_by_accept;
    result.rejected_by_limits = rejected_by_limits;
  };
  // The best attempt that is no solution, while no solution is known.
  const auto keep_if_best = [&](int restart) {
    if (!have_solution && (!have_result || ws.attempt.f < best_f)) {
      result = ws.attempt;
      result.restart = restart;
      best_f = ws.attempt.f;
      have_result = true;
    }
  };
  for (int restart = 0; restart <= restarts && !out_of_time && !stopped && !ended; ++restart) {
    if (restart == 0) {
      ws.seed = seed;
    } else if (limited) {
      sampler.sample_near(robot, seed, options.consistency_limits, ws.seed);
      restarts_made = restart;
    } else {
      sampler.sample(robot, ws.seed);
      restarts_made = restart;
    }
    for (std::size_t b = 0; b < chain_.size(); ++b) {
      if (options.stop.stop_requested()) {
        stopped = true;
        break;
      }
      if (have_result && deadline.passed()) {
        out_of_time = true;
        break;
      }
      chain_[b]->solve(objective, ws.seed, options, deadline, *ws.backends[b], ws.attempt);
      iterations += ws.attempt.iterations;
      if (ws.attempt.status == SolveStatus::kInvalidInput) {
        result = ws.attempt;
        result.elapsed_us = 1e3 * elapsed_ms();
        return;
      }
      if (ws.attempt.converged()) {
        if (!admit(robot, options, hooks, seed, ws.attempt.q, rejected_by_limits,
                   rejected_by_accept)) {
          keep_if_best(restart);
          break;  // a refused candidate: on to the next restart, from a new seed
        }
        // A solution met before adds nothing; a new one replaces the best if it scores higher.
        const bool distinct =
            searching || hooks.on_solution ? add_if_distinct(robot, ws.attempt, ws) : true;
        if (distinct) {
          const double attempt_score =
              !searching   ? 0.0
              : hooks.cost ? -hooks.cost(ws.attempt.q)
                           : score(select, robot, seed, ws.attempt.q, *ws.kinematics);
          if (!have_solution || attempt_score > best_score) {
            result = ws.attempt;
            result.restart = restart;
            best_score = attempt_score;
            have_solution = true;
            have_result = true;
          }
          if (hooks.on_solution &&
              !hooks.on_solution(ws.solutions[static_cast<std::size_t>(ws.solutions_found - 1)])) {
            ended = true;
          }
        }
        if (!searching) ended = true;
        break;  // the chain stops at the backend that converged; on to the next restart
      }
      keep_if_best(restart);
      if (ws.attempt.status == SolveStatus::kStopped) {
        stopped = true;
        break;
      }
      if (ws.attempt.status == SolveStatus::kTimeLimit) {
        out_of_time = true;
        break;
      }
    }
  }
  finish();
  if (!have_result) {
    // Stopped before any run: no q to return.
    result.q.setConstant(robot.dof(), std::numeric_limits<double>::quiet_NaN());
    result.f = result.err_rot = result.err_pos = std::numeric_limits<double>::quiet_NaN();
    result.backend = name();
    result.restart = 0;
    result.trace.clear();
  }
  if (stopped) {
    result.status = SolveStatus::kStopped;
    result.message = have_solution ? "stopped; q is the best solution found before the stop"
                                   : "stopped before a solution was found";
  } else if (have_solution) {
    return;
  } else if (rejected_by_accept + rejected_by_limits > 0) {
    result.status = SolveStatus::kRejected;
    result.message = "every converged candidate was refused (by accept or the consistency limits)";
  } else if (out_of_time || deadline.passed()) {
    result.status = SolveStatus::kTimeLimit;
    result.message = "time budget spent without reaching the tolerances";
  }
}

SolveResult Solver::solve(const Objective& objective, const Eigen::Ref<const Eigen::VectorXd>& seed,
                          const SolverOptions& options, const SearchHooks& hooks) const {
  auto ws = make_workspace(objective.robot());
  SolveResult result;
  solve(objective, seed, options, hooks, *ws, result);
  return result;
}

std::string consistency_limits_problem(const Robot& robot, const Eigen::VectorXd& limits) {
  if (limits.size() == 0) return {};
  if (limits.size() != robot.dof()) {
    return "consistency limits: " + std::to_string(limits.size()) + " values for a robot of " +
           std::to_string(robot.dof()) + " joints";
  }
  for (Eigen::Index i = 0; i < limits.size(); ++i) {
    if (!(limits[i] >= 0.0)) {
      return "consistency limit " + std::to_string(i + 1) + " (joint '" +
             robot.joint(static_cast<int>(i)).name + "'): " + std::to_string(limits[i]) +
             " is not a value >= 0 (inf: free)";
    }
  }
  return {};
}

}  // namespace screwik
