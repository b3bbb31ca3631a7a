#include "levenberg_marquardt_backend.hpp"
#include "native_backends.hpp"
#include "screwik/backends/native.hpp"

namespace screwik {

void register_native_backends(BackendRegistry& registry) {
  using namespace native;
  registry.add<NewtonRaphsonBackend>(
      "nr",
      "Newton-Raphson on the twist error with the space Jacobian pseudo-inverse "
      "(Modern Robotics 6.2.2), the paper's baseline");
  registry.add<CcdBackend>(
      "ccd", "cyclic coordinate descent: one joint at a time in closed form (paper eqs. 54-55)");
  registry.add<IccdBackend>(
      "iccd",
      "improved CCD (paper Algorithm 1): parallel revolute and prismatic runs move as groups");
  registry.add<NiccdBackend>(
      "niccd",
      "Newton + improved CCD (paper Algorithm 2) with the lambda-rescaling escape from "
      "local minima, and a half-turn of one joint where rescaling no longer moves");
  registry.add<LevenbergMarquardtBackend>(
      "lm",
      "Levenberg-Marquardt on the residual form of f (not from the paper): fast, and quick to "
      "give up on a seed, for use with restarts");
}

}  // namespace screwik
