#include "coordinate_descent.hpp"
#include "native_backends.hpp"

namespace screwik::native {

StepKind CcdBackend::iterate(const Objective& objective, const NiccdOptions&, NativeWorkspace& ws,
                             IterationState&) const {
  coordinate_sweep(objective, ws.q, 0, objective.robot().dof(), ws.kinematics, ws.suffix);
  return steps::kCcd;
}

}  // namespace screwik::native
