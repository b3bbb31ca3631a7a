// The one way every options type says what is wrong with it (its `std::string problem() const`,
// empty when valid, in the style of Ceres's Solver::Options::IsValid): the first broken rule, as
// "option 'FIELD' must be RULE, got VALUE". The library, the CLI and Python all call problem(), so
// all three accept exactly the same values (docs/options.md lists the rules).
#pragma once

#include <optional>
#include <string>

namespace screwik {

class OptionCheck {
 public:
  // Records "option 'field' must be `rule`, got `value`" unless `valid`; only the first broken
  // rule is kept.
  OptionCheck& require(bool valid, const char* field, const char* rule, double value);
  // An unset optional passes; a set one must be `valid`.
  OptionCheck& require_if_set(const std::optional<double>& value, bool valid, const char* field,
                              const char* rule);
  // Keeps `problem` (another type's problem(), say) unless a rule broke first.
  OptionCheck& include(std::string problem);

  const std::string& problem() const { return problem_; }

 private:
  std::string problem_;
};

// The rules most options share: a finite number ≥ 0, a finite number > 0, and a budget in ms
// (≥ 0, infinity allowed and meaning none, NaN refused).
bool is_finite_non_negative(double value);
bool is_finite_positive(double value);
bool is_budget(double value);

}  // namespace screwik
