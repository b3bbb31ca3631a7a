// What the paper's four native backends share: the workspace, the options and the outer loop
// (the eq-77 stopping test, the trace, the time budget, stall detection and returning the best
// iterate). Each backend supplies one outer iteration.
#pragma once

#include <limits>

#include "iccd_pass.hpp"
#include "native_workspace.hpp"
#include "screwik/backend_support.hpp"
#include "screwik/backends/native.hpp"

namespace screwik::native {

// State carried from one outer iteration to the next (NICCD's t, flag₁ and its escape history).
struct IterationState {
  double t = 1.0;
  bool newton_allowed = true;  // flag₁ of Algorithm 2
  // f where the last rescaled ICCD pass landed (NaN: none since the last half-turn), and how
  // many half-turns NICCD has made in place of a rescaled pass that landed there again.
  double f_last_escape = std::numeric_limits<double>::quiet_NaN();
  int half_turns = 0;
  const SolveMonitor* monitor = nullptr;  // its eq-77 test is Algorithm 2's line 18
};

class NativeBackend : public Backend {
 public:
  void check_robot(const Robot& robot) const override;
  std::string goal_problem(GoalKind kind) const override;

 protected:
  // `parameters` hold every native option; nr and ccd use epsilon_2 and stall_iterations only.
  NativeBackend(BackendInfo info, const NiccdOptions& parameters);

  std::unique_ptr<BackendWorkspace> create_workspace(const Robot& robot) const override;
  RunEnd run(const Objective& objective, const Eigen::VectorXd& seed, const RunOptions& options,
             BackendWorkspace& workspace, SolveMonitor& monitor, Eigen::VectorXd& q) const override;

  // Whether the backend takes bounded and weighted goals (Goal::uses_log_error): nr does; the
  // coordinate descents do not, since the log-map error is not sinusoidal in one joint.
  virtual bool takes_log_error_goals() const { return false; }

  // Moves ws.q by one outer iteration and says which step it took.
  virtual StepKind iterate(const Objective& objective, const NiccdOptions& parameters,
                           NativeWorkspace& ws, IterationState& state) const = 0;

 private:
  NiccdOptions parameters_;
};

// nr's and ccd's options from `options` (NativeOptions or settings), checked.
NiccdOptions resolve_native_options(const BackendInfo& info, const BackendOptions& options);
// iccd's and niccd's options from `options` (NiccdOptions or settings), checked.
NiccdOptions resolve_niccd_options(const BackendInfo& info, const BackendOptions& options);

}  // namespace screwik::native
