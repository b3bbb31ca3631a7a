// What the four native backends share: the workspace, the settings, and the outer loop (seed
// checks, λ override, the eq-77 stopping test, the trace, the time budget, stall detection and
// returning the best iterate). Each backend supplies one outer iteration.
#pragma once

#include <limits>

#include "iccd_pass.hpp"
#include "native_workspace.hpp"
#include "screwik/backend.hpp"

namespace screwik::niccd {

struct NativeParameters {
  IccdParameters iccd;
  // ε₂ of Algorithm 2 (and of eq. 18 for CCD): an outer step shorter than this, in
  // configuration_distance, counts as "Θ did not move".
  double epsilon_2 = 1e-10;
  // Stop with local_minimum after this many iterations without lowering f by a relative 1e-9
  // (0: never; ignored when both tolerances are 0, i.e. when running to the iteration limit).
  // Off by default: NICCD's escapes and NR's non-monotone steps often succeed after 25 or more
  // such iterations (UR5, Simulation III: NICCD 90.6 % with 25, 95.4 % without).
  int stall_iterations = 0;
  // NICCD's λ-rescaling: t is multiplied or divided by this at each escape (Algorithm 2 uses 2).
  double rescale_factor = 1000.0;
};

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
  void check_settings(const std::map<std::string, std::string>& settings) const override;
  std::unique_ptr<BackendWorkspace> make_workspace(const Robot& robot) const override;
  void solve(const Objective& objective, const Eigen::VectorXd& seed, const SolveOptions& options,
             BackendWorkspace& workspace, SolveResult& result) const override;

 protected:
  // Moves ws.q by one outer iteration and says which step it took.
  virtual StepKind iterate(const Objective& objective, const NativeParameters& parameters,
                           NativeWorkspace& ws, IterationState& state) const = 0;
  // Whether the ICCD settings (epsilon_ca, max_inner) mean anything to this backend.
  virtual bool uses_iccd() const { return false; }

 private:
  NativeParameters parse(const std::map<std::string, std::string>& settings) const;
};

}  // namespace screwik::niccd
