#include "comparison.hpp"

#include "screwik/error.hpp"
#include "screwik/length_unit.hpp"

namespace screwik::cli {

ComparisonTolerance comparison_tolerance(const std::string& preset, const Robot& robot,
                                         std::optional<double> tol_rot,
                                         std::optional<double> tol_pos) {
  ComparisonTolerance tolerance{preset, 0.0, 0.0, robot.length_unit()};
  if (preset == "standard") {
    tolerance.rot = 1e-5;
    if (!tol_pos) {
      const std::optional<double> metres = metres_per_unit(robot.length_unit());
      if (!metres) {
        throw InputError("--tolerance standard is 1e-5 m, but robot '" + robot.name() +
                         "' has length unit '" + robot.length_unit() +
                         "', which screwik cannot convert (known: " + known_length_units() +
                         "); give --tol-pos in the model's unit");
      }
      tolerance.pos = 1e-5 / *metres;
    }
  } else if (preset == "strict") {
    tolerance.rot = 1e-9;
    tolerance.pos = 1e-9 * robot.length_scale();
  } else {
    throw InputError("--tolerance must be standard or strict, got '" + preset + "'");
  }
  if (tol_rot || tol_pos) tolerance.name = "custom";
  if (tol_rot) tolerance.rot = *tol_rot;
  if (tol_pos) tolerance.pos = *tol_pos;
  return tolerance;
}

}  // namespace screwik::cli
