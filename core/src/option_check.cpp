#include "screwik/option_check.hpp"

#include <charconv>
#include <cmath>

namespace screwik {

OptionCheck& OptionCheck::require(bool valid, const char* field, const char* rule, double value) {
  if (valid || !problem_.empty()) return *this;
  char shortest[32];  // the shortest text that reads back as `value`
  const std::to_chars_result end = std::to_chars(shortest, shortest + sizeof shortest, value);
  problem_ = std::string("option '") + field + "' must be " + rule + ", got " +
             std::string(shortest, end.ptr);
  return *this;
}

OptionCheck& OptionCheck::require_if_set(const std::optional<double>& value, bool valid,
                                         const char* field, const char* rule) {
  return value ? require(valid, field, rule, *value) : *this;
}

OptionCheck& OptionCheck::include(std::string problem) {
  if (problem_.empty()) problem_ = std::move(problem);
  return *this;
}

bool is_finite_non_negative(double value) { return std::isfinite(value) && value >= 0.0; }
bool is_finite_positive(double value) { return std::isfinite(value) && value > 0.0; }
bool is_budget(double value) { return value >= 0.0; }

}  // namespace screwik
