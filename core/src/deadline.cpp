#include "screwik/deadline.hpp"

#include <algorithm>

#include "screwik/run_options.hpp"

namespace screwik {

Deadline Deadline::after(Clock::time_point start, std::optional<double> budget_ms) {
  if (!budget_ms || !(*budget_ms >= 0.0) || *budget_ms > kLongestBudgetMs) return {};
  return Deadline(start + std::chrono::duration_cast<Clock::duration>(
                              std::chrono::duration<double, std::milli>(*budget_ms)));
}

Deadline Deadline::earlier(const Deadline& a, const Deadline& b) {
  if (!a.at_) return b;
  if (!b.at_) return a;
  return Deadline(std::min(*a.at_, *b.at_));
}

std::optional<double> Deadline::remaining_seconds() const {
  if (!at_) return std::nullopt;
  if (*at_ == Clock::time_point::min()) return 0.0;
  return std::max(0.0, std::chrono::duration<double>(*at_ - Clock::now()).count());
}

}  // namespace screwik
