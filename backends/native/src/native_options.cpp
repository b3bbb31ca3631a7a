#include <cmath>

#include "screwik/backends/native.hpp"
#include "screwik/option_check.hpp"

namespace screwik {
namespace {

OptionCheck& check_common(OptionCheck& check, double epsilon_2, int stall_iterations) {
  return check
      .require(is_finite_non_negative(epsilon_2), "epsilon_2", "a finite number >= 0", epsilon_2)
      .require(stall_iterations >= 0, "stall_iterations", ">= 0 (0: never)", stall_iterations);
}

}  // namespace

std::string NativeOptions::problem() const {
  OptionCheck check;
  return check_common(check, epsilon_2, stall_iterations).problem();
}

std::string NiccdOptions::problem() const {
  OptionCheck check;
  check
      .require(is_finite_non_negative(epsilon_ca), "epsilon_ca", "a finite number >= 0", epsilon_ca)
      .require(max_inner >= 1, "max_inner", ">= 1", max_inner)
      .require(is_finite_positive(rescale_factor), "rescale_factor", "a finite number > 0",
               rescale_factor);
  return check_common(check, epsilon_2, stall_iterations).problem();
}

std::string LevenbergMarquardtOptions::problem() const {
  return OptionCheck()
      .require(is_finite_positive(initial_damping), "initial_damping", "a finite number > 0",
               initial_damping)
      .require(max_damping > initial_damping && std::isfinite(max_damping), "max_damping",
               "finite and > initial_damping", max_damping)
      .require(stall_iterations >= 0, "stall_iterations", ">= 0 (0: never stall)", stall_iterations)
      .require(stall_decrease >= 0 && stall_decrease < 1, "stall_decrease", "in [0, 1)",
               stall_decrease)
      .problem();
}

}  // namespace screwik
