// The success tolerance of `screwik compare` (the benchmark protocol, docs/benchmark.md), chosen
// by --tolerance and overridden by --tol-rot/--tol-pos. The comparison itself is the library's
// run_comparison (screwik/comparison.hpp).
#pragma once

#include <optional>
#include <string>

#include "screwik/robot.hpp"
#include "screwik/verification.hpp"

namespace screwik::cli {

// The success tolerances, on the eq-77 errors:
//   standard: Err_R ≤ 1e-5 and Err_P ≤ 1e-5 m, converted to the model's length unit
//             (0.01 mm in a mm model), TRAC-IK's published protocol;
//   strict:   Err_R ≤ 1e-9 and Err_P ≤ 1e-9·L (L: the model's length scale).
struct ComparisonTolerance {
  std::string name;  // "standard", "strict" or "custom" when --tol-rot/--tol-pos override
  double rot = 0.0;
  double pos = 0.0;
  std::string unit;  // the model's length unit

  PoseTolerance bounds() const { return {rot, pos}; }
};

// Throws InputError for an unknown preset, or for "standard" on a model whose length unit is not
// known (then --tol-pos must be given).
ComparisonTolerance comparison_tolerance(const std::string& preset, const Robot& robot,
                                         std::optional<double> tol_rot,
                                         std::optional<double> tol_pos);

}  // namespace screwik::cli
