// The moment a solve's time budget ends, or none. A Solver starts one Deadline when a solve starts
// and every backend run, the selection search and the posture phase read that same object; a
// backend's inner loops test it between their own steps, and remaining_seconds() is the one
// conversion to the seconds that Ceres, NLopt and KDL take.
#pragma once

#include <chrono>
#include <optional>

namespace screwik {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  // No deadline: never passed.
  Deadline() = default;
  explicit Deadline(Clock::time_point at) : at_(at) {}
  // `budget_ms` after `start`; none when the budget is unset, NaN, negative or above
  // kLongestBudgetMs (run_options.hpp), so that the arithmetic cannot overflow the clock.
  static Deadline after(Clock::time_point start, std::optional<double> budget_ms);
  // A deadline that has already passed.
  static Deadline passed_already() { return Deadline(Clock::time_point::min()); }
  // The earlier of two deadlines (none is later than any).
  static Deadline earlier(const Deadline& a, const Deadline& b);

  bool passed() const { return at_ && Clock::now() >= *at_; }
  // What is left in seconds (≥ 0), or nullopt without a deadline.
  std::optional<double> remaining_seconds() const;
  const std::optional<Clock::time_point>& at() const { return at_; }

 private:
  std::optional<Clock::time_point> at_;
};

}  // namespace screwik
