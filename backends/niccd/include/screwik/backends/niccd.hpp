// The native solvers behind the Backend interface, the paper's four:
//   "nr"    Newton–Raphson on the twist error (Modern Robotics §6.2.2), the paper's baseline;
//   "ccd"   cyclic coordinate descent, one joint at a time in closed form (eqs. 54–55);
//   "iccd"  improved CCD, Algorithm 1: consecutive parallel revolute joints and consecutive
//           prismatic joints move together as groups;
//   "niccd" Newton + ICCD, Algorithm 2, with the λ-rescaling escape from local minima;
// and one that is not from the paper:
//   "lm"    Levenberg–Marquardt on the residual form of the same objective, the default solver.
#pragma once

#include "screwik/registry.hpp"

namespace screwik {

void register_niccd_backends(BackendRegistry& registry);

}  // namespace screwik
