// The one interface every optimisation backend implements: given the objective (robot + target
// pose), a seed Θ₀ and the run's options, return a result.
//
// Backend::solve is the one public entry point and is not virtual: it checks the seed, λ, the
// options and the workspace, starts the clock, calls the backend's protected run(), and verifies
// the returned Θ by screwik's own forward kinematics — so every backend reports alike, and a
// backend's claim of convergence is never taken on trust. A backend implements create_workspace()
// and run() (see screwik/backend_support.hpp for the helpers run() uses).
//
// Backends are const and hold no mutable state; a solve writes only into a BackendWorkspace made
// by the same backend for the same robot, so any number of threads can solve at once, each with
// its own workspace.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "screwik/deadline.hpp"
#include "screwik/objective.hpp"
#include "screwik/robot.hpp"
#include "screwik/run_options.hpp"
#include "screwik/solve_result.hpp"
#include "screwik/workspace.hpp"

namespace screwik {

class SolveMonitor;

// A backend's registered name ("lm") and one-line description.
struct BackendInfo {
  std::string name;
  std::string description;
};

// Scratch space of one backend for one robot (which holds a core Workspace among the backend's
// own temporaries). It remembers the backend and the robot it was made for — the robot by a
// fingerprint of its content, so another robot with the same joint count is refused too.
class BackendWorkspace {
 public:
  explicit BackendWorkspace(const Robot& robot);
  virtual ~BackendWorkspace() = default;
  BackendWorkspace(const BackendWorkspace&) = delete;
  BackendWorkspace& operator=(const BackendWorkspace&) = delete;

  const std::string& backend() const { return backend_; }
  const std::string& robot_name() const { return robot_name_; }
  std::uint64_t robot_fingerprint() const { return robot_fingerprint_; }

  // Forward kinematics of the robot, which every backend needs.
  Workspace kinematics;

 private:
  friend class Backend;
  std::string backend_;
  std::string robot_name_;
  std::uint64_t robot_fingerprint_;
};

// How a run ended, as the backend saw it; Backend::solve verifies it.
struct RunEnd {
  SolveStatus status = SolveStatus::kIterationLimit;
  int iterations = 0;
  // Why it stopped short, if it did; must outlive the run (a literal, or text in the workspace).
  std::string_view message;
};

class Backend {
 public:
  virtual ~Backend() = default;
  Backend(const Backend&) = delete;
  Backend& operator=(const Backend&) = delete;

  const std::string& name() const { return info_.name; }
  const std::string& description() const { return info_.description; }

  // Throws InputError when the backend cannot handle this robot (e.g. too many joints).
  virtual void check_robot(const Robot& robot) const { (void)robot; }

  // Why this backend cannot solve goals of `kind` (naming the backend and the goal), or empty when
  // it can. Backend::solve answers such a goal with SolveStatus::kInvalidInput and this reason.
  virtual std::string goal_problem(GoalKind kind) const {
    (void)kind;
    return {};
  }

  // A workspace for `robot`, after check_robot. It keeps no reference to `robot`, only its
  // fingerprint.
  std::unique_ptr<BackendWorkspace> make_workspace(const Robot& robot) const;

  // Solves from `seed`, with the objective's λ, until options.time_budget_ms from now. Never
  // throws on bad input: a seed of the wrong size or with NaN, options with a problem()
  // (run_options.hpp), a goal the backend cannot solve (goal_problem), or a workspace made for
  // another robot or backend comes back as SolveStatus::kInvalidInput with a message. A returned
  // q is always within the limits, with continuous joints in (−π, π]; `converged` means
  // screwik's FK of q meets the tolerances.
  void solve(const Objective& objective, const Eigen::VectorXd& seed, const RunOptions& options,
             BackendWorkspace& workspace, SolveResult& result) const;
  // The same run until `deadline` instead (options.time_budget_ms is not read): how a Solver
  // hands its one deadline to every run. A deadline that has passed still makes one step.
  void solve(const Objective& objective, const Eigen::VectorXd& seed, const RunOptions& options,
             const Deadline& deadline, BackendWorkspace& workspace, SolveResult& result) const;
  // Convenience: makes a workspace for this one solve.
  SolveResult solve(const Objective& objective, const Eigen::VectorXd& seed,
                    const RunOptions& options = {}) const;

 protected:
  explicit Backend(BackendInfo info) : info_(std::move(info)) {}

  // A new workspace for `robot` (already accepted by check_robot).
  virtual std::unique_ptr<BackendWorkspace> create_workspace(const Robot& robot) const = 0;

  // One run from `seed` (checked: robot.dof() finite values) toward a goal the backend takes
  // (goal_problem is empty). `workspace` was made by this backend for this robot; λ is
  // objective.lambda(). Leaves the Θ to return in q (sized robot.dof()), records
  // the trace through `monitor`, and says how it ended.
  virtual RunEnd run(const Objective& objective, const Eigen::VectorXd& seed,
                     const RunOptions& options, BackendWorkspace& workspace, SolveMonitor& monitor,
                     Eigen::VectorXd& q) const = 0;

 private:
  BackendInfo info_;
};

}  // namespace screwik
