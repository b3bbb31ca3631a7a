#include "iccd_pass.hpp"
#include "native_backends.hpp"

namespace screwik::native {

StepKind IccdBackend::iterate(const Objective& objective, const NiccdOptions& parameters,
                              NativeWorkspace& ws, IterationState& state) const {
  iccd_pass(objective, parameters, ws.q, ws, state.monitor->deadline());
  return steps::kIccd;
}

}  // namespace screwik::native
