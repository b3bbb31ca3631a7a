#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <sstream>
#include <stop_token>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "conversions.hpp"
#include "interrupt.hpp"
#include "screwik/batch.hpp"
#include "screwik/error.hpp"
#include "screwik/goal.hpp"
#include "screwik/objective.hpp"
#include "screwik/pose_error.hpp"
#include "screwik/posture.hpp"
#include "screwik/registry.hpp"
#include "screwik/search.hpp"
#include "screwik/selection.hpp"
#include "screwik/trajectory.hpp"
#include "screwik/workspace_pool.hpp"

namespace screwik::python {

namespace {

using RobotPtr = std::shared_ptr<Robot>;  // pybind11 holders are not const; Robot is immutable

struct Result {
  py::array_t<double> q;
  std::string status;
  bool converged = false;
  double err_rot = 0.0, err_pos = 0.0, err_angle = 0.0, f = 0.0;
  std::string goal_label;
  int iterations = 0;
  double time_us = 0.0;
  std::string backend;
  int restart = 0, restarts = 0;
  std::string selected_by;
  int solutions_seen = 0, posture_steps = 0;
  int rejected_by_accept = 0, rejected_by_limits = 0;
  std::string message;
};

struct BatchResult {
  py::array_t<double> q, err_rot, err_pos, time_us;
  py::array_t<bool> converged;
  py::array_t<int> iterations, restart;
  py::list status, message;
  bool stopped = false;
};

struct TrajectoryResult {
  py::array_t<double> t, q, velocity, acceleration, achieved_position, err_rot, err_pos, solve_us;
  py::array_t<bool> converged, jump, branch_change;
  py::array_t<int> iterations;
  py::list status, phase;
  int converged_count = 0, jumps = 0;
  std::vector<int> branch_changes;
  double mean_solve_us = 0.0, median_solve_us = 0.0;
};

// A name parsed by `parse`, else ValueError listing the valid `names`.
template <class Parse>
auto named(const py::handle& value, const std::string& key, Parse parse,
           const std::vector<std::string>& names) {
  const auto parsed = py::isinstance<py::str>(value) ? parse(std::string(py::str(value)))
                                                     : decltype(parse(std::string())){};
  if (!parsed) {
    std::string known;
    for (const std::string& name : names) known += (known.empty() ? "'" : ", '") + name + "'";
    throw py::value_error("Solver option " + key + " must be one of " + known + ", got " +
                          std::string(py::repr(value)));
  }
  return *parsed;
}

// Consistency limits (SolverOptions::consistency_limits): dof values >= 0, inf allowed; ValueError
// with the library's message otherwise.
Eigen::VectorXd consistency_limits(const Robot& robot, const py::handle& value) {
  const DoubleArray array = as_double_array(value, "consistency_limits");
  if (array.ndim() != 1) {
    throw py::value_error("consistency_limits must be a 1-D array of " +
                          std::to_string(robot.dof()) + " values, got shape " + shape_text(array));
  }
  const Eigen::VectorXd limits =
      Eigen::Map<const Eigen::VectorXd>(array.data(), static_cast<Eigen::Index>(array.shape(0)));
  if (const std::string problem = consistency_limits_problem(robot, limits); !problem.empty()) {
    throw py::value_error(problem);
  }
  return limits;
}

// Python callables as hooks: called with the GIL held (the search runs without it), q as a new
// array; an exception propagates out of the search. The hooks hold the callables by handle (they
// are copied without the GIL, in a batch), so the callables must outlive them: the caller's
// arguments do.
SearchHooks python_hooks(const py::handle& accept, const py::handle& cost) {
  for (const auto& [f, name] : {std::pair{accept, "accept"}, std::pair{cost, "cost"}}) {
    if (!f.is_none() && !PyCallable_Check(f.ptr())) {
      throw py::value_error(std::string(name) + " must be callable as " + name + "(q), or None");
    }
  }
  SearchHooks hooks;
  if (!accept.is_none()) {
    hooks.accept = [accept](const Eigen::Ref<const Eigen::VectorXd>& q) {
      py::gil_scoped_acquire acquire;
      return py::cast<bool>(py::bool_(accept(to_numpy(Eigen::VectorXd(q)))));
    };
  }
  if (!cost.is_none()) {
    hooks.cost = [cost](const Eigen::Ref<const Eigen::VectorXd>& q) {
      py::gil_scoped_acquire acquire;
      return py::cast<double>(cost(to_numpy(Eigen::VectorXd(q))));
    };
  }
  return hooks;
}

// A Python or numpy bool, which options never take as a number (True is not 1 ms).
bool is_bool(const py::handle& value) {
  return py::isinstance<py::bool_>(value) ||
         py::isinstance(value, py::module_::import("numpy").attr("bool_"));
}

// An options keyword's number: an int or a float (numpy's too), never a bool; ValueError naming
// the option otherwise. The range rules are the options type's problem().
double option_number(const py::handle& value, const std::string& key) {
  if (is_bool(value) || !PyNumber_Check(value.ptr()) || py::isinstance<py::str>(value)) {
    throw py::value_error("option '" + key + "' must be a number, got " +
                          std::string(py::repr(value)));
  }
  try {
    return value.cast<double>();
  } catch (const py::error_already_set&) {
    throw py::value_error("option '" + key + "' must be a number within the range of a double");
  } catch (const py::cast_error&) {
    throw py::value_error("option '" + key + "' must be a number, got " +
                          std::string(py::repr(value)));
  }
}

std::optional<double> option_number_or_none(const py::handle& value, const std::string& key) {
  if (value.is_none()) return std::nullopt;
  return option_number(value, key);
}

// An options keyword's integer (anything with __index__, numpy's too), within the C++ field's
// type, never a bool; ValueError naming the option otherwise, so nothing is truncated.
template <class Integer>
Integer option_integer(const py::handle& value, const std::string& key,
                       Integer lowest = std::numeric_limits<Integer>::min()) {
  constexpr Integer highest = std::numeric_limits<Integer>::max();
  if (is_bool(value) || PyIndex_Check(value.ptr()) == 0) {
    throw py::value_error("option '" + key + "' must be an integer, got " +
                          std::string(py::repr(value)));
  }
  const auto number = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if (!number) throw py::error_already_set();
  if (number < py::int_(lowest) || number > py::int_(highest)) {
    throw py::value_error("option '" + key + "' must be an integer in [" + std::to_string(lowest) +
                          ", " + std::to_string(highest) + "], got " + std::string(py::str(value)));
  }
  return number.cast<Integer>();
}

// A problem() of SolverOptions in the Python keywords' names (posture.max_steps is
// max_posture_steps, lambda is lambda_, …).
std::string in_keyword_terms(std::string problem) {
  for (const auto& [field, keyword] :
       {std::pair{"'posture.max_steps'", "'max_posture_steps'"},
        std::pair{"'posture.weights'", "'posture_weights'"},
        std::pair{"'posture.preferred'", "'preferred'"}, std::pair{"'lambda'", "'lambda_'"}}) {
    if (const std::size_t at = problem.find(field); at != std::string::npos) {
      problem.replace(at, std::strlen(field), keyword);
    }
  }
  return problem;
}

// The SolverOptions a Python Solver for `robot` takes as keywords, one keyword per field:
// tol_rot, tol_pos, max_iterations, time_budget_ms, max_restarts, random_seed, lambda_ (`lambda`
// is a Python keyword), select, posture (posture.kind), preferred (posture.preferred),
// posture_weights (posture.weights), max_posture_steps (posture.max_steps), consistency_limits;
// `settings` are the backends' settings. Checked by SolverOptions::problem(), as the library and
// the CLI check them.
SolverOptions solver_options(const Robot& robot, const py::kwargs& kwargs,
                             BackendSettings& settings) {
  SolverOptions options;
  for (const auto& [key_handle, value] : kwargs) {
    const std::string key = py::str(key_handle);
    const bool unset = value.is_none();
    if (key == "tol_rot") {
      options.tol_rot = option_number(value, key);
    } else if (key == "tol_pos") {
      options.tol_pos = option_number_or_none(value, key);
    } else if (key == "max_iterations") {
      options.max_iterations = option_integer<int>(value, key);
    } else if (key == "time_budget_ms") {
      options.time_budget_ms = option_number_or_none(value, key);
    } else if (key == "max_restarts") {
      options.max_restarts = option_integer<int>(value, key);
    } else if (key == "random_seed") {
      options.random_seed = option_integer<std::uint64_t>(value, key);
    } else if (key == "lambda_" || key == "lambda") {
      options.lambda = option_number_or_none(value, key);
    } else if (key == "select") {
      options.select = named(
          value, key, [](const std::string& name) { return parse_selection(name); },
          selection_names());
    } else if (key == "posture") {
      options.posture.kind = named(
          value, key, [](const std::string& name) { return parse_posture_kind(name); },
          posture_kind_names());
    } else if (key == "preferred") {
      if (!unset) options.posture.preferred = joint_vector(robot, value, key);
    } else if (key == "posture_weights") {
      if (!unset) options.posture.weights = joint_vector(robot, value, key);
    } else if (key == "max_posture_steps") {
      options.posture.max_steps = option_integer<int>(value, key);
    } else if (key == "consistency_limits") {
      if (!unset) options.consistency_limits = consistency_limits(robot, value);
    } else if (key == "settings") {
      if (unset) continue;
      if (!py::isinstance<py::dict>(value)) {
        throw py::value_error("Solver option settings must be a dict of backend settings");
      }
      for (const auto& [k, v] : value.cast<py::dict>()) {
        settings[py::str(k)] = py::isinstance<py::bool_>(v) ? (v.cast<bool>() ? "true" : "false")
                                                            : std::string(py::str(v));
      }
    } else {
      throw py::value_error("Solver has no option '" + key +
                            "' (known: tol_rot, tol_pos, max_iterations, time_budget_ms, "
                            "max_restarts, random_seed, lambda_, select, posture, preferred, "
                            "posture_weights, max_posture_steps, consistency_limits, settings)");
    }
  }
  std::string problem = options.problem();
  if (problem.empty()) problem = posture_problem(robot, options.posture);
  if (!problem.empty()) throw py::value_error(in_keyword_terms(std::move(problem)));
  return options;
}

// What Solver.solutions() returns: the search of solve_all on a worker thread without the GIL,
// each accepted solution queued for the Python iterator. Closing or deleting the iterator requests
// stop and waits for the worker. Refers to the Solver (kept alive by the binding).
class SolutionStream {
 public:
  SolutionStream(const Solver& solver, RobotPtr robot, const Goal& goal, Eigen::VectorXd seed,
                 SolverOptions options, py::object accept, std::optional<long> max_solutions)
      : robot_(std::move(robot)),
        objective_(*robot_, goal),
        seed_(std::move(seed)),
        options_(std::move(options)),
        accept_(std::move(accept)),
        max_solutions_(max_solutions),
        hooks_(python_hooks(accept_, py::none())),
        workspace_(solver.make_workspace(*robot_)) {
    options_.stop = stop_.get_token();
    hooks_.on_solution = [this](const Solution& solution) {
      const std::lock_guard lock(mutex_);
      queue_.push_back(solution.q);
      ++found_;
      ready_.notify_one();
      return !max_solutions_ || found_ < *max_solutions_;
    };
    worker_ = std::thread([this, &solver] {
      try {
        solver.solve_all(objective_, seed_, options_, hooks_, *workspace_, result_);
      } catch (...) {
        error_ = std::current_exception();
      }
      const std::lock_guard lock(mutex_);
      done_ = true;
      ready_.notify_one();
    });
  }
  SolutionStream(const SolutionStream&) = delete;
  SolutionStream& operator=(const SolutionStream&) = delete;
  ~SolutionStream() { close(); }

  // The next solution; StopIteration once the search has ended and every solution was taken; the
  // exception of a hook, once the solutions before it were taken.
  py::array_t<double> next() {
    std::optional<Eigen::VectorXd> q;
    {
      py::gil_scoped_release release;
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [&] { return !queue_.empty() || done_; });
      if (!queue_.empty()) {
        q = std::move(queue_.front());
        queue_.pop_front();
      }
    }
    if (q) return to_numpy(*q);
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    throw py::stop_iteration();
  }

  // Requests stop and waits for the worker (which may need the GIL for accept).
  void close() {
    if (!worker_.joinable()) return;
    py::gil_scoped_release release;
    stop_.request_stop();
    worker_.join();
  }

 private:
  RobotPtr robot_;
  Objective objective_;
  Eigen::VectorXd seed_;
  SolverOptions options_;
  py::object accept_;
  std::optional<long> max_solutions_;
  SearchHooks hooks_;
  std::unique_ptr<Solver::Workspace> workspace_;
  SolveResult result_;
  std::stop_source stop_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Eigen::VectorXd> queue_;
  long found_ = 0;
  bool done_ = false;
  std::exception_ptr error_;
  std::thread worker_;  // last: started once everything it uses is made
};

class PySolver {
 public:
  PySolver(RobotPtr robot, const std::string& chain, const py::kwargs& kwargs)
      : robot_(std::move(robot)), solver_(make_solver(chain, {})) {
    if (!robot_) throw py::value_error("Solver needs a robot, got None");
    BackendSettings settings;
    options_ = solver_options(*robot_, kwargs, settings);
    if (!settings.empty()) solver_ = make_solver(chain, settings);
    pool_ = std::make_unique<WorkspacePool>(solver_, *robot_);  // every backend takes the robot
  }

  const RobotPtr& robot() const { return robot_; }
  std::string name() const { return solver_.name(); }

  py::dict options() const {
    py::dict out;
    out["tol_rot"] = options_.tol_rot;
    out["tol_pos"] = options_.tol_pos ? py::cast(*options_.tol_pos) : py::none();
    out["max_iterations"] = options_.max_iterations;
    out["time_budget_ms"] =
        options_.time_budget_ms ? py::cast(*options_.time_budget_ms) : py::none();
    out["max_restarts"] = options_.max_restarts;
    out["random_seed"] = options_.random_seed;
    out["lambda_"] = options_.lambda ? py::cast(*options_.lambda) : py::none();
    out["select"] = to_string(options_.select);
    out["posture"] = to_string(options_.posture.kind);
    const auto vector_or_none = [](const Eigen::VectorXd& v) -> py::object {
      return v.size() == 0 ? py::object(py::none()) : py::object(to_numpy(v));
    };
    out["preferred"] = vector_or_none(options_.posture.preferred);
    out["posture_weights"] = vector_or_none(options_.posture.weights);
    out["max_posture_steps"] = options_.posture.max_steps;
    out["consistency_limits"] = vector_or_none(options_.consistency_limits);
    return out;
  }

  Result solve(const py::handle& target, const py::handle& seed, const py::handle& accept,
               const py::handle& cost, const py::handle& limits) {
    const SearchHooks hooks = python_hooks(accept, cost);
    const SolverOptions options = call_options(limits);
    SolveResult result;
    run_solver(target, seed, result,
               [&](const Objective& objective, const Eigen::VectorXd& q0, Solver::Workspace& ws) {
                 solver_.solve(objective, q0, options, hooks, ws, result);
               });
    Result out;
    out.q = to_numpy(result.q);
    out.status = to_string(result.status);
    out.converged = result.converged();
    out.err_rot = result.err_rot;
    out.err_pos = result.err_pos;
    out.err_angle = result.err_angle;
    out.goal_label = result.goal_label;
    out.f = result.f;
    out.iterations = result.iterations;
    out.time_us = result.elapsed_us;
    out.backend = result.backend;
    out.restart = result.restart;
    out.restarts = result.restarts;
    out.selected_by = to_string(result.selected_by);
    out.solutions_seen = result.solutions_seen;
    out.posture_steps = result.posture_steps;
    out.rejected_by_accept = result.rejected_by_accept;
    out.rejected_by_limits = result.rejected_by_limits;
    out.message = result.message;
    return out;
  }

  py::list solve_all(const py::handle& target, const py::handle& seed, const py::handle& accept,
                     const py::handle& limits) {
    const SearchHooks hooks = python_hooks(accept, py::none());
    const SolverOptions options = call_options(limits);
    SolveResult result;
    std::vector<Solution> solutions;
    run_solver(target, seed, result,
               [&](const Objective& objective, const Eigen::VectorXd& q0, Solver::Workspace& ws) {
                 solver_.solve_all(objective, q0, options, hooks, ws, result);
                 const std::span<const Solution> found = ws.found_solutions();
                 solutions.assign(found.begin(), found.end());
               });
    py::list out;
    for (const Solution& solution : solutions) out.append(to_numpy(solution.q));
    return out;
  }

  BatchResult solve_batch(const py::handle& targets, const py::handle& seeds,
                          const py::handle& threads, const py::handle& progress,
                          const py::handle& accept, const py::handle& limits) {
    const SearchHooks hooks = python_hooks(accept, py::none());
    const SolverOptions options = call_options(limits);
    std::vector<Target> batch = batch_targets(targets);
    batch_seeds(seeds, batch);
    const int thread_count = threads.is_none() ? default_threads() : checked_threads(threads);
    if (!progress.is_none() && !PyCallable_Check(progress.ptr())) {
      throw py::value_error("progress must be callable as progress(done, total)");
    }

    std::vector<SolveResult> results;
    std::stop_source stop;  // Ctrl-C (run_interruptible), or progress
    std::optional<py::error_already_set> progress_error;
    BatchControl control;
    control.stop = stop.get_token();
    if (!progress.is_none()) {
      control.progress = [&](std::size_t done, std::size_t total) {
        py::gil_scoped_acquire acquire;
        if (progress_error) return;
        try {
          const py::object answer = progress(done, total);
          if (answer.is(py::bool_(false))) stop.request_stop();
        } catch (py::error_already_set& error) {
          progress_error = std::move(error);
          stop.request_stop();
        }
      };
    }
    BatchSummary summary;
    run_interruptible(stop, [&] {
      BatchSolver solver(solver_, *robot_, thread_count);
      summary = solver.solve(batch, options, results, control, hooks);
    });
    if (progress_error) throw std::move(*progress_error);
    return batch_result(results, summary);
  }

  std::unique_ptr<SolutionStream> solutions(const py::handle& target, const py::handle& seed,
                                            const py::handle& accept,
                                            const py::handle& max_solutions) {
    std::optional<long> most;
    if (!max_solutions.is_none()) {
      if (!py::isinstance<py::int_>(max_solutions) || py::isinstance<py::bool_>(max_solutions) ||
          max_solutions.cast<py::int_>() < py::int_(1)) {
        throw py::value_error("max_solutions must be an integer of at least 1, or None");
      }
      most = max_solutions.cast<long>();
    }
    if (!accept.is_none() && !PyCallable_Check(accept.ptr())) {
      throw py::value_error("accept must be callable as accept(q), or None");
    }
    const Goal goal = py::isinstance<Goal>(target) ? target.cast<Goal>()
                                                   : Goal::pose(target_pose(target, "target"));
    Eigen::VectorXd q0 =
        seed.is_none() ? robot_->nominal_configuration() : joint_vector(*robot_, seed, "seed");
    return std::make_unique<SolutionStream>(solver_, robot_, goal, std::move(q0), options_,
                                            py::reinterpret_borrow<py::object>(accept), most);
  }

  TrajectoryResult solve_trajectory(const py::handle& times, const py::handle& poses,
                                    const py::handle& seed, const py::handle& jump_rad,
                                    const py::handle& near_restarts,
                                    const py::handle& near_radius_rad,
                                    const py::handle& point_budget_ms,
                                    const py::handle& path_budget_ms,
                                    const py::handle& accept) const {
    TrackingOptions tracking;
    tracking.jump_rad = option_number(jump_rad, "jump_rad");
    tracking.near_restarts = option_integer<int>(near_restarts, "near_restarts");
    tracking.near_radius_rad = option_number(near_radius_rad, "near_radius_rad");
    tracking.point_budget_ms = option_number_or_none(point_budget_ms, "point_budget_ms");
    tracking.path_budget_ms = option_number_or_none(path_budget_ms, "path_budget_ms");
    if (const std::string problem = tracking.problem(); !problem.empty()) {
      throw py::value_error(problem);
    }
    const std::vector<Target> targets = pose_targets(poses, "poses");
    const DoubleArray t = as_double_array(times, "times");
    if (t.ndim() != 1 || static_cast<std::size_t>(t.shape(0)) != targets.size()) {
      throw py::value_error("times must be a 1-D array of one time per pose (" +
                            std::to_string(targets.size()) + "); got shape " + shape_text(t));
    }
    std::vector<TimedPose> path(targets.size());
    for (std::size_t i = 0; i < path.size(); ++i) {
      const double time = t.at(static_cast<py::ssize_t>(i));
      if (!std::isfinite(time)) {
        throw py::value_error("times[" + std::to_string(i) + "] is NaN or infinity");
      }
      path[i] = {time, targets[i].pose};
    }
    const Eigen::VectorXd q0 =
        seed.is_none() ? robot_->nominal_configuration() : joint_vector(*robot_, seed, "seed");
    const SearchHooks hooks = python_hooks(accept, py::none());
    std::stop_source stop;
    SolverOptions options = options_;
    options.stop = stop.get_token();
    Trajectory trajectory;
    // InputError (a path of one pose, times that do not increase) is ValueError once the GIL is
    // back.
    run_interruptible(stop, [&] {
      trajectory = screwik::solve_trajectory(*robot_, path, solver_, options, q0, tracking, hooks);
    });
    return trajectory_result(trajectory);
  }

 private:
  // The Solver's options, with `limits` (unless None) replacing the consistency limits.
  SolverOptions call_options(const py::handle& limits) const {
    SolverOptions options = options_;
    if (!limits.is_none()) options.consistency_limits = consistency_limits(*robot_, limits);
    return options;
  }

  // Runs `run(objective, q0, ws)`, which fills `result`, without the GIL for a target and seed as
  // solve() takes them, on a workspace of the pool. Bad input, and a result of invalid_input, are
  // ValueError.
  template <class Run>
  void run_solver(const py::handle& target, const py::handle& seed, SolveResult& result, Run run) {
    // Goal::pose throws InputError (ValueError) for a bad rotation.
    const Goal goal = py::isinstance<Goal>(target) ? target.cast<Goal>()
                                                   : Goal::pose(target_pose(target, "target"));
    const Eigen::VectorXd q0 =
        seed.is_none() ? robot_->nominal_configuration() : joint_vector(*robot_, seed, "seed");
    const Objective objective(*robot_, goal);
    {
      py::gil_scoped_release release;
      const WorkspacePool::Lease ws(*pool_);
      run(objective, q0, *ws);
    }
    if (result.status == SolveStatus::kInvalidInput) throw py::value_error(result.message);
  }

  static int default_threads() {
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  static int checked_threads(const py::handle& threads) {
    if (!py::isinstance<py::int_>(threads) || py::isinstance<py::bool_>(threads) ||
        threads.cast<py::int_>() < py::int_(1) || threads.cast<py::int_>() > py::int_(1024)) {
      throw py::value_error("threads must be an integer from 1 to 1024, or None (every core)");
    }
    return threads.cast<int>();
  }

  // (N, 4, 4) poses, (N, 7) positions with quaternions, each checked (a rotation in SO(3)), or a
  // sequence of N Goals.
  std::vector<Target> batch_targets(const py::handle& targets) const {
    if ((py::isinstance<py::list>(targets) || py::isinstance<py::tuple>(targets)) &&
        py::len(targets) > 0 &&
        py::isinstance<Goal>(py::reinterpret_borrow<py::sequence>(targets)[0])) {
      const py::sequence sequence = py::reinterpret_borrow<py::sequence>(targets);
      std::vector<Target> out;
      out.reserve(sequence.size());
      for (std::size_t i = 0; i < sequence.size(); ++i) {
        if (!py::isinstance<Goal>(sequence[i])) {
          throw py::value_error("targets[" + std::to_string(i) +
                                "] is not a Goal (a list of targets is of Goals only)");
        }
        const Goal goal = sequence[i].cast<Goal>();
        out.push_back({goal.pose(), std::nullopt, goal});
      }
      return out;
    }
    return pose_targets(targets, "targets");
  }

  // (N, 4, 4) poses or (N, 7) positions with quaternions, each checked (a rotation in SO(3)); the
  // errors name `what`[i].
  std::vector<Target> pose_targets(const py::handle& poses, const std::string& what) const {
    const DoubleArray array = as_double_array(poses, what);
    const bool matrices = array.ndim() == 3 && array.shape(1) == 4 && array.shape(2) == 4;
    const bool position_quaternions = array.ndim() == 2 && array.shape(1) == 7;
    if (!matrices && !position_quaternions) {
      throw py::value_error(what +
                            " must be an (N, 4, 4) array of poses or an (N, 7) array of x, y, z, "
                            "qw, qx, qy, qz; got shape " +
                            shape_text(array));
    }
    const py::ssize_t count = array.shape(0);
    std::vector<Target> out(static_cast<std::size_t>(count));
    for (py::ssize_t i = 0; i < count; ++i) {
      const std::string entry = what + "[" + std::to_string(i) + "]";
      Target& target = out[static_cast<std::size_t>(i)];
      if (matrices) {
        const double* data = array.data() + 16 * i;
        for (int k = 0; k < 16; ++k) {
          if (!std::isfinite(data[k])) throw py::value_error(entry + " contains NaN or infinity");
        }
        target.pose = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(data);
      } else {
        target.pose = pose_from_position_quaternion(array.data() + 7 * i, entry);
      }
      try {
        const Objective check(*robot_, target.pose);
      } catch (const InputError& error) {
        throw py::value_error(entry + ": " + error.what());
      }
    }
    return out;
  }

  // None, an (N, dof) array, or a sequence of N entries, each None or dof values.
  void batch_seeds(const py::handle& seeds, std::vector<Target>& targets) const {
    if (seeds.is_none()) return;
    const std::size_t count = targets.size();
    if (py::isinstance<py::list>(seeds) || py::isinstance<py::tuple>(seeds)) {
      const py::sequence sequence = py::reinterpret_borrow<py::sequence>(seeds);
      if (sequence.size() != count) {
        throw py::value_error("seeds has " + std::to_string(sequence.size()) + " entries for " +
                              std::to_string(count) + " targets");
      }
      for (std::size_t i = 0; i < count; ++i) {
        if (!sequence[i].is_none()) {
          targets[i].seed = joint_vector(*robot_, sequence[i], "seeds[" + std::to_string(i) + "]");
        }
      }
      return;
    }
    const DoubleArray array = as_double_array(seeds, "seeds");
    if (array.ndim() != 2 || static_cast<std::size_t>(array.shape(0)) != count ||
        array.shape(1) != robot_->dof()) {
      throw py::value_error("seeds must be None, a list, or an (N, dof) = (" +
                            std::to_string(count) + ", " + std::to_string(robot_->dof()) +
                            ") array; got shape " + shape_text(array));
    }
    for (std::size_t i = 0; i < count; ++i) {
      const py::object row = array[py::int_(i)];
      targets[i].seed = joint_vector(*robot_, row, "seeds[" + std::to_string(i) + "]");
    }
  }

  TrajectoryResult trajectory_result(const Trajectory& trajectory) const {
    const auto count = static_cast<py::ssize_t>(trajectory.points.size());
    const py::ssize_t dof = robot_->dof();
    TrajectoryResult out;
    out.t = py::array_t<double>(count);
    out.q = py::array_t<double>({count, dof});
    out.velocity = py::array_t<double>({count, dof});
    out.acceleration = py::array_t<double>({count, dof});
    out.achieved_position = py::array_t<double>({count, py::ssize_t{3}});
    out.err_rot = py::array_t<double>(count);
    out.err_pos = py::array_t<double>(count);
    out.solve_us = py::array_t<double>(count);
    out.converged = py::array_t<bool>(count);
    out.jump = py::array_t<bool>(count);
    out.branch_change = py::array_t<bool>(count);
    out.iterations = py::array_t<int>(count);
    const auto copy_row = [](const Eigen::VectorXd& row, py::array_t<double>& to, py::ssize_t i) {
      std::copy(row.data(), row.data() + row.size(), to.mutable_data() + i * row.size());
    };
    for (py::ssize_t i = 0; i < count; ++i) {
      const TrajectoryPoint& point = trajectory.points[static_cast<std::size_t>(i)];
      out.t.mutable_at(i) = point.target.t;
      copy_row(point.q, out.q, i);
      copy_row(point.velocity, out.velocity, i);
      copy_row(point.acceleration, out.acceleration, i);
      copy_row(point.achieved_position, out.achieved_position, i);
      out.err_rot.mutable_at(i) = point.err_rot;
      out.err_pos.mutable_at(i) = point.err_pos;
      out.solve_us.mutable_at(i) = point.solve_us;
      out.converged.mutable_at(i) = point.status == SolveStatus::kConverged;
      out.jump.mutable_at(i) = point.jump;
      out.branch_change.mutable_at(i) = point.branch_change;
      out.iterations.mutable_at(i) = point.iterations;
      out.status.append(to_string(point.status));
      out.phase.append(to_string(point.phase));
    }
    out.converged_count = trajectory.converged;
    out.jumps = trajectory.jumps;
    out.branch_changes = trajectory.branch_changes;
    out.mean_solve_us = trajectory.mean_solve_us;
    out.median_solve_us = trajectory.median_solve_us;
    return out;
  }

  BatchResult batch_result(const std::vector<SolveResult>& results,
                           const BatchSummary& summary) const {
    const auto count = static_cast<py::ssize_t>(results.size());
    const py::ssize_t dof = robot_->dof();
    BatchResult out;
    out.q = py::array_t<double>({count, dof});
    out.err_rot = py::array_t<double>(count);
    out.err_pos = py::array_t<double>(count);
    out.time_us = py::array_t<double>(count);
    out.converged = py::array_t<bool>(count);
    out.iterations = py::array_t<int>(count);
    out.restart = py::array_t<int>(count);
    double* q = out.q.mutable_data();
    for (py::ssize_t i = 0; i < count; ++i) {
      const SolveResult& r = results[static_cast<std::size_t>(i)];
      std::copy(r.q.data(), r.q.data() + dof, q + i * dof);
      out.err_rot.mutable_at(i) = r.err_rot;
      out.err_pos.mutable_at(i) = r.err_pos;
      out.time_us.mutable_at(i) = r.elapsed_us;
      out.converged.mutable_at(i) = r.converged();
      out.iterations.mutable_at(i) = r.iterations;
      out.restart.mutable_at(i) = r.restart;
      out.status.append(to_string(r.status));
      out.message.append(r.message);
    }
    out.stopped = summary.stopped;
    return out;
  }

  RobotPtr robot_;
  Solver solver_;
  SolverOptions options_;
  std::unique_ptr<WorkspacePool> pool_;  // the workspaces of solve() and solve_all()
};

// "  name=value    what" lines with the values aligned.
std::string option_line(const std::string& name_value, const std::string& what) {
  std::string line = "  " + name_value;
  line.resize(std::max<std::size_t>(line.size() + 1, 24), ' ');
  return line + what + "\n";
}

template <class T>
std::string text_of(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The Solver's docstring, with the C++ defaults (SolverOptions{}) filled in.
std::string solver_doc() {
  const SolverOptions defaults;
  return R"(Solver(robot, chain="lm", **options)

Inverse kinematics for one robot with a backend or a fallback chain "a+b+c" (see backends()):
each backend runs from the seed until one converges, then random restarts from seeds drawn within
the limits. Safe to use from several Python threads at once; solve and solve_batch release the GIL.

Options (keywords; the defaults are the C++ library's SolverOptions):
)" + option_line("tol_rot=" + text_of(defaults.tol_rot), "convergence bound on Err_R (eq. 77)") +
         option_line("tol_pos=None",
                     "bound on Err_P in the robot's length unit; None: 1e-9 * robot.length_scale") +
         option_line("max_iterations=" + text_of(defaults.max_iterations),
                     "iteration limit of each backend run") +
         option_line("time_budget_ms=None",
                     "wall-clock budget of a whole solve (chain and restarts); None: no budget") +
         option_line("max_restarts=" + text_of(defaults.max_restarts),
                     "random restarts after the chain fails from the seed") +
         option_line("random_seed=" + text_of(defaults.random_seed),
                     "seeds the restarts (restart k always uses the k-th seed, per target)") +
         option_line("lambda_=None",
                     "weight of the position error in f = RErr + lambda * PErr; None: the robot's "
                     "default (eq. 75)") +
         option_line("select=\"first\"",
                     "which converged solution: first (no search), closest (to the seed), "
                     "manipulability or condition (the largest); all but first search the whole "
                     "budget (None: 5 ms)") +
         option_line("posture=\"none\"",
                     "improves the converged q in the goal's null space: preferred (Liegeois' "
                     "distance to a configuration) or manipulability") +
         option_line("preferred=None",
                     "posture='preferred': the configuration; None: the middle of the limits") +
         option_line("posture_weights=None",
                     "posture='preferred': per-joint weights >= 0; None: 1/range^2") +
         option_line("max_posture_steps=" + text_of(defaults.posture.max_steps),
                     "null-space steps tried at most") +
         option_line("consistency_limits=None",
                     "dof bounds >= 0 (inf: free) on |q - seed| per joint: restarts are drawn "
                     "within them, solutions outside them refused") +
         option_line("settings=None",
                     "backend settings: {\"key\": value} for every backend of the chain, "
                     "{\"lm.key\": value} for one") +
         R"(
With no time budget, results are reproducible: the same target and seed give the same q, on any
number of threads. Bad options, robots or chains are ValueError with the library's message.)";
}

}  // namespace

void bind_solver(py::module_& m) {
  py::class_<Result>(m, "SolveResult", "What Solver.solve returns.")
      .def_readonly("q", &Result::q, "The joint values found (the best ones when not converged).")
      .def_readonly("status", &Result::status,
                    "How the solve ended: 'converged'; 'iteration_limit', 'time_limit' or "
                    "'local_minimum' (q is the best found); 'stopped' (a stop ended the search: "
                    "solutions() closed); 'rejected' (candidates converged, but accept or the "
                    "consistency limits refused them all); 'invalid_input' (raised as ValueError "
                    "by solve(), a status only in solve_batch).")
      .def_readonly("converged", &Result::converged, "status == 'converged'.")
      .def_readonly("err_rot", &Result::err_rot, "Err_R of eq. 77 at q, by screwik's FK.")
      .def_readonly("err_angle", &Result::err_angle,
                    "Err_R as the goal's own angle in radians: between the reached and the target "
                    "rotation (pose, orientation), between the tool axis and the direction "
                    "(axis), 0 for a position goal; NaN without a solution.")
      .def_readonly("goal_label", &Result::goal_label,
                    "The goal solved for: 'pose', 'position', 'orientation', 'axis', 'bounded' "
                    "or 'weighted'.")
      .def_readonly("err_pos", &Result::err_pos,
                    "Err_P of eq. 77 at q, in the robot's length unit.")
      .def_readonly("f", &Result::f, "The objective RErr + lambda * PErr at q.")
      .def_readonly("iterations", &Result::iterations, "Iterations of every attempt, summed.")
      .def_readonly("time_us", &Result::time_us, "Wall-clock time of the solve, microseconds.")
      .def_readonly("backend", &Result::backend, "The backend that produced q.")
      .def_readonly("restart", &Result::restart, "The restart that produced q (0: from the seed).")
      .def_readonly("restarts", &Result::restarts, "How many restarts were made.")
      .def_readonly("selected_by", &Result::selected_by,
                    "The criterion that chose q: the select option ('first', 'closest', ...), or "
                    "'custom' (a cost).")
      .def_readonly("solutions_seen", &Result::solutions_seen,
                    "Distinct converged solutions met (select='first': 1 or 0).")
      .def_readonly("posture_steps", &Result::posture_steps,
                    "The posture steps kept after the goal was met (the posture option).")
      .def_readonly("rejected_by_accept", &Result::rejected_by_accept,
                    "Converged candidates that accept refused.")
      .def_readonly("rejected_by_limits", &Result::rejected_by_limits,
                    "Converged candidates outside the consistency limits (refused before accept).")
      .def_readonly("message", &Result::message, "Why it did not converge, or ''.")
      .def("__repr__", [](const Result& r) {
        std::ostringstream out;
        out << "<screwik.SolveResult " << r.status << ", err_rot " << r.err_rot << ", err_pos "
            << r.err_pos << ", " << r.iterations << " iterations, " << r.time_us << " us>";
        return out.str();
      });

  py::class_<BatchResult>(m, "BatchResult",
                          "What Solver.solve_batch returns: one entry per target, in order.")
      .def_readonly("q", &BatchResult::q, "(N, dof) array of the joint values found.")
      .def_readonly("status", &BatchResult::status, "N status strings, as SolveResult.status.")
      .def_readonly("converged", &BatchResult::converged, "(N,) bool array.")
      .def_readonly("err_rot", &BatchResult::err_rot, "(N,) array of Err_R.")
      .def_readonly("err_pos", &BatchResult::err_pos, "(N,) array of Err_P.")
      .def_readonly("iterations", &BatchResult::iterations, "(N,) array of iteration counts.")
      .def_readonly("time_us", &BatchResult::time_us, "(N,) array of solve times, microseconds.")
      .def_readonly("restart", &BatchResult::restart,
                    "(N,) array: the restart that produced each q.")
      .def_readonly("message", &BatchResult::message, "N messages ('' when converged).")
      .def_readonly("stopped", &BatchResult::stopped,
                    "True when progress returned False before every target was solved (the "
                    "unsolved ones have status 'stopped', NaN q).")
      .def("__len__", [](const BatchResult& r) { return r.status.size(); });

  py::class_<TrajectoryResult>(
      m, "Trajectory",
      "What Solver.solve_trajectory returns: one row per pose of the path, in order.")
      .def_readonly("t", &TrajectoryResult::t, "(N,) array of the poses' times, s.")
      .def_readonly("q", &TrajectoryResult::q,
                    "(N, dof) array of the joint values, continuous along the path (a joint that "
                    "spans a full turn is moved by whole turns, so it may leave (-pi, pi]).")
      .def_readonly("velocity", &TrajectoryResult::velocity,
                    "(N, dof) joint velocities: central differences, one-sided at the ends.")
      .def_readonly("acceleration", &TrajectoryResult::acceleration,
                    "(N, dof) joint accelerations: second differences on the path's times (the "
                    "ends repeat their neighbour's; zero for a path of two poses).")
      .def_readonly("achieved_position", &TrajectoryResult::achieved_position,
                    "(N, 3) array of the tool positions FK(q), to draw beside the desired path.")
      .def_readonly("err_rot", &TrajectoryResult::err_rot, "(N,) array of Err_R.")
      .def_readonly("err_pos", &TrajectoryResult::err_pos, "(N,) array of Err_P.")
      .def_readonly("solve_us", &TrajectoryResult::solve_us,
                    "(N,) array of each point's solve time, microseconds.")
      .def_readonly("iterations", &TrajectoryResult::iterations,
                    "(N,) array of each point's iterations.")
      .def_readonly("converged", &TrajectoryResult::converged, "(N,) bool array.")
      .def_readonly("status", &TrajectoryResult::status, "N status strings.")
      .def_readonly("phase", &TrajectoryResult::phase,
                    "N strings, how each q was found: 'warm_start' (from the previous solution), "
                    "'near_restart' (a seed near it), 'random_restart', or 'not_solved' (the "
                    "path's budget was spent before it).")
      .def_readonly("jump", &TrajectoryResult::jump,
                    "(N,) bool array: a joint moved more than jump_rad since the previous point.")
      .def_readonly("branch_change", &TrajectoryResult::branch_change,
                    "(N,) bool array: the point converged more than jump_rad from the last "
                    "converged point (another IK branch).")
      .def_readonly("converged_count", &TrajectoryResult::converged_count,
                    "How many points converged.")
      .def_readonly("jumps", &TrajectoryResult::jumps, "How many points jumped.")
      .def_readonly("branch_changes", &TrajectoryResult::branch_changes,
                    "The indices of the points with branch_change.")
      .def_readonly("mean_solve_us", &TrajectoryResult::mean_solve_us,
                    "The mean solve time of a point, microseconds.")
      .def_readonly("median_solve_us", &TrajectoryResult::median_solve_us,
                    "The median solve time of a point, microseconds.")
      .def("__len__", [](const TrajectoryResult& r) { return r.status.size(); })
      .def("__repr__", [](const TrajectoryResult& r) {
        std::ostringstream out;
        out << "<screwik.Trajectory " << r.status.size() << " points, " << r.converged_count
            << " converged, " << r.jumps << " jumps, median " << r.median_solve_us << " us>";
        return out.str();
      });

  py::class_<SolutionStream>(m, "Solutions",
                             "What Solver.solutions returns: an iterator of solutions.")
      .def("__iter__", [](py::object self) { return self; })
      .def("__next__", &SolutionStream::next)
      .def("close", &SolutionStream::close, "Stops the search and waits for it to end.");

  py::class_<PySolver>(m, "Solver", solver_doc().c_str())
      .def(py::init<RobotPtr, const std::string&, const py::kwargs&>(), py::arg("robot"),
           py::arg("chain") = default_solver_chain())
      .def_property_readonly("robot", &PySolver::robot, "The robot it solves for.")
      .def_property_readonly("name", &PySolver::name, "The chain, \"a+b+c\".")
      .def_property_readonly("options", &PySolver::options, "The options in force, as a dict.")
      .def(
          "solve", &PySolver::solve, py::arg("target"), py::arg("seed") = py::none(),
          py::arg("accept") = py::none(), py::arg("cost") = py::none(),
          py::arg("consistency_limits") = py::none(),
          R"(solve(target, seed=None, accept=None, cost=None, consistency_limits=None) -> SolveResult

target: a 4x4 pose, 7 values (x, y, z, qw, qx, qy, qz: the order of `screwik solve --pose`), a
(position, quaternion) pair, or a Goal; positions in the robot's length unit, the quaternion of
norm 1. err_rot and err_pos are the goal's own measures (Goal.error).
seed: dof joint values to start from; None: robot.nominal_configuration(). Releases the GIL.
accept: None, or accept(q) -> bool, called on each converged candidate (a collision check, say):
a refused one is not a solution, and the search goes on from new seeds (status 'rejected' when
every candidate was refused).
cost: None, or cost(q) -> float, lower is better: replaces select, searches the whole budget
(as select other than first), and the result's selected_by is 'custom'.
consistency_limits: None (the Solver's), or dof bounds >= 0 (inf: free) on |q - seed| per joint
for this call: restarts are drawn within them and solutions outside them refused.
accept and cost are called with the GIL held; an exception they raise is raised here.
An unreachable target still returns its best q with its status; bad input is ValueError.)")
      .def("solve_all", &PySolver::solve_all, py::arg("target"), py::arg("seed") = py::none(),
           py::arg("accept") = py::none(), py::arg("consistency_limits") = py::none(),
           R"(solve_all(target, seed=None, accept=None, consistency_limits=None) -> list of arrays

Every distinct converged solution found (the IK branches, told apart to 1e-3 rad) by restarts
that go on after a solution converges, until max_restarts or the time budget (None: 5 ms, TRAC-IK's
timeout; float('inf') leaves max_restarts alone, and the list reproducible). target and seed are
as solve() takes them; an unreachable target gives an empty list; only solutions that accept and
the consistency limits take are listed (as solve() says). Releases the GIL.)")
      .def("solutions", &PySolver::solutions, py::arg("target"), py::arg("seed") = py::none(),
           py::arg("accept") = py::none(), py::arg("max_solutions") = py::none(),
           py::keep_alive<0, 1>(),
           R"(solutions(target, seed=None, accept=None, max_solutions=None) -> iterator of arrays

The distinct solutions of solve_all's search, lazily, in the order found: the search runs on a
worker thread without the GIL and queues each solution accept takes (called with the GIL held).
It ends after max_solutions solutions (None: at max_restarts or the time budget, as solve_all).
Closing the iterator (close(), or deleting it) stops the search. An exception accept raises is
raised by the iteration that reaches it.)")
      .def(
          "solve_batch", &PySolver::solve_batch, py::arg("targets"), py::arg("seeds") = py::none(),
          py::arg("threads") = py::none(), py::arg("progress") = py::none(),
          py::arg("accept") = py::none(), py::arg("consistency_limits") = py::none(),
          R"(solve_batch(targets, seeds=None, threads=None, progress=None, accept=None, consistency_limits=None) -> BatchResult

targets: an (N, 4, 4) array of poses, an (N, 7) array of x, y, z, qw, qx, qy, qz, or a list of N
Goals.
seeds: None (every target from robot.nominal_configuration()), an (N, dof) array, or a list of N
entries, each None or dof values.
threads: how many threads solve (None: every core). Each target is solved exactly as solve()
would solve it, so without a time budget the results are identical for any thread count.
progress: called as progress(done, total) after each target (from a solving thread, with the
GIL); returning False stops the batch (the targets in progress and those not started get status
'stopped'), an exception stops it and is raised here.
accept, consistency_limits: as solve() takes them; accept is called from the solving threads,
with the GIL held.
Every target and seed is checked before solving (ValueError naming targets[i] or seeds[i]); the
GIL is released while solving.
Ctrl-C (a KeyboardInterrupt pending on the main thread, checked every 50 ms) stops the batch: each
solve in progress ends within one iteration of its backend (KDL: one slice, at most 50), no other
is started, and KeyboardInterrupt is raised.)")
      .def(
          "solve_trajectory", &PySolver::solve_trajectory, py::arg("times"), py::arg("poses"),
          py::arg("seed") = py::none(), py::arg("jump_rad") = TrackingOptions{}.jump_rad,
          py::arg("near_restarts") = TrackingOptions{}.near_restarts,
          py::arg("near_radius_rad") = TrackingOptions{}.near_radius_rad,
          py::arg("point_budget_ms") = py::none(), py::arg("path_budget_ms") = py::none(),
          py::arg("accept") = py::none(),
          R"(solve_trajectory(times, poses, seed=None, jump_rad=0.5, near_restarts=20, near_radius_rad=0.3, point_budget_ms=None, path_budget_ms=None, accept=None) -> Trajectory

Tracks a timed path: poses (an (N, 4, 4) or (N, 7) array, as solve_batch takes them) reached at
times (N increasing values, s), N >= 2. The first pose is solved from seed (None:
robot.nominal_configuration()), each next one from the last converged solution. When that warm
start fails, up to near_restarts seeds within near_radius_rad (prismatic joints: scaled by the
robot's length) of the previous solution are tried, then the Solver's random restarts with the
closest solution kept. A step is a jump when a revolute joint moves more than jump_rad. The
Solver's select option does not apply. point_budget_ms bounds each point, all its attempts
together (None: the Solver's time_budget_ms); path_budget_ms (None: none) bounds the whole path,
and a point reached after it is spent is 'time_limit' at the last converged solution. accept:
None, or accept(q) -> bool, called (with the GIL) on each converged candidate of every attempt,
as solve() calls it. Releases the GIL; bad input is ValueError. Ctrl-C stops it as it stops
solve_batch, and raises KeyboardInterrupt.)");

  m.def(
      "backends",
      [] {
        py::dict out;
        for (const BackendInfo& info : BackendRegistry::global().list()) {
          out[py::str(info.name)] = info.description;
        }
        return out;
      },
      "backends() -> dict: the backends this build has, {name: description}; a Solver's chain "
      "joins "
      "names with '+'.");
  m.def("default_chain", &default_solver_chain,
        "default_chain() -> str: the default chain of Solver, \"lm\".");
}

}  // namespace screwik::python
