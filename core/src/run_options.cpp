#include "screwik/run_options.hpp"

#include "screwik/option_check.hpp"

namespace screwik {

std::string RunOptions::problem() const {
  return OptionCheck()
      .require(is_finite_non_negative(tol_rot), "tol_rot", "a finite number >= 0", tol_rot)
      .require_if_set(tol_pos, tol_pos && is_finite_non_negative(*tol_pos), "tol_pos",
                      "a finite number >= 0")
      .require(max_iterations >= 0, "max_iterations", "an integer >= 0", max_iterations)
      .require_if_set(time_budget_ms, time_budget_ms && is_budget(*time_budget_ms),
                      "time_budget_ms", ">= 0 (0: one step; inf: none)")
      .problem();
}

}  // namespace screwik
