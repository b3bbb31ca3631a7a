// The paper's four native backends. "Iteration" for each:
//   nr     one Newton–Raphson step Θ ← Θ + pinv(J_s) V_s on the space twist error (for bounded
//          and weighted goals the Gauss-Newton step Θ ← Θ − pinv(∂ρ/∂Θ) ρ);
//   ccd    one sweep over every joint, each set to its closed-form one-joint minimiser;
//   iccd   one pass of Algorithm 1 over every group (inner group loops included);
//   niccd  one pass of Algorithm 2's loop, whatever Newton/ICCD/rescaled-ICCD steps it takes.
#pragma once

#include "native_backend.hpp"

namespace screwik::native {

class NewtonRaphsonBackend final : public NativeBackend {
 public:
  NewtonRaphsonBackend(const BackendInfo& info, const BackendOptions& options)
      : NativeBackend(info, resolve_native_options(info, options)) {}

 protected:
  bool takes_log_error_goals() const override { return true; }
  StepKind iterate(const Objective& objective, const NiccdOptions& parameters, NativeWorkspace& ws,
                   IterationState& state) const override;
};

class CcdBackend final : public NativeBackend {
 public:
  CcdBackend(const BackendInfo& info, const BackendOptions& options)
      : NativeBackend(info, resolve_native_options(info, options)) {}

 protected:
  StepKind iterate(const Objective& objective, const NiccdOptions& parameters, NativeWorkspace& ws,
                   IterationState& state) const override;
};

class IccdBackend final : public NativeBackend {
 public:
  IccdBackend(const BackendInfo& info, const BackendOptions& options)
      : NativeBackend(info, resolve_niccd_options(info, options)) {}

 protected:
  StepKind iterate(const Objective& objective, const NiccdOptions& parameters, NativeWorkspace& ws,
                   IterationState& state) const override;
};

class NiccdBackend final : public NativeBackend {
 public:
  NiccdBackend(const BackendInfo& info, const BackendOptions& options)
      : NativeBackend(info, resolve_niccd_options(info, options)) {}

 protected:
  StepKind iterate(const Objective& objective, const NiccdOptions& parameters, NativeWorkspace& ws,
                   IterationState& state) const override;
};

}  // namespace screwik::native
