#include "log_goal_flags.hpp"

#include <sstream>
#include <vector>

#include "number_list.hpp"
#include "screwik/error.hpp"

namespace screwik::cli {
namespace {

constexpr const char* kBoundsForm = "\"bx by bz brx bry brz\"";
constexpr const char* kWeightsForm = "\"wx wy wz wrx wry wrz\"";

// Six entries separated by spaces or commas, each a finite number >= 0 or, with `allow_free`,
// inf.
Vector6d parse_six(const std::string& text, const std::string& option, bool allow_free) {
  const std::vector<double> values =
      parse_number_list(text, option, allow_free ? Infinities::kAccepted : Infinities::kRejected);
  if (values.size() != 6) {
    throw InputError(option + " takes 6 numbers " + (allow_free ? kBoundsForm : kWeightsForm) +
                     ", got " + std::to_string(values.size()));
  }
  for (std::size_t k = 0; k < 6; ++k) {
    if (!(values[k] >= 0.0)) {
      std::ostringstream out;
      out << option << ": value " << k + 1 << " (" << values[k] << ") must be >= 0"
          << (allow_free ? " (inf: free)" : "");
      throw InputError(out.str());
    }
  }
  return Eigen::Map<const Vector6d>(values.data());
}

ErrorFrame frame_of(const std::string& text) {
  return text.empty() ? ErrorFrame::kTool : *parse_error_frame(text);
}

}  // namespace

Vector6d parse_bounds(const std::string& text, const std::string& option) {
  return parse_six(text, option, true);
}

Vector6d parse_weights(const std::string& text, const std::string& option) {
  return parse_six(text, option, false);
}

void LogGoalFlags::add_to(CLI::App& command) {
  command.add_option("--bounds", bounds,
                     "bounded goal: the half-widths " + std::string(kBoundsForm) +
                         " of the box around the pose, in the model's length unit and radians, "
                         "per component of the log-map error; inf leaves one free");
  command
      .add_option("--bounds-frame", bounds_frame,
                  "the frame of --bounds: tool (TRAC-IK's, the default) or base")
      ->check(CLI::IsMember(error_frame_names()));
  command.add_option("--weights", weights,
                     "weighted goal: the weights " + std::string(kWeightsForm) +
                         " (>= 0, unitless: 1 1 1 1 1 1 weighs as the pose objective) on the "
                         "components of the log-map error; 0 leaves one free");
  command
      .add_option("--weights-frame", weights_frame,
                  "the frame of --weights: tool (the default) or base")
      ->check(CLI::IsMember(error_frame_names()));
}

std::optional<GoalKind> LogGoalFlags::kind() const {
  if (!bounds.empty() && !weights.empty()) {
    throw InputError("--bounds and --weights do not go together (a goal is bounded or weighted)");
  }
  if (!bounds_frame.empty() && bounds.empty()) {
    throw InputError("--bounds-frame goes with --bounds");
  }
  if (!weights_frame.empty() && weights.empty()) {
    throw InputError("--weights-frame goes with --weights");
  }
  if (!bounds.empty()) return GoalKind::kBounded;
  if (!weights.empty()) return GoalKind::kWeighted;
  return std::nullopt;
}

Goal LogGoalFlags::make(GoalKind goal, const Eigen::Matrix4d& pose) const {
  const std::optional<GoalKind> given = kind();
  if (goal == GoalKind::kBounded && given != goal) {
    throw InputError("--goal bounded needs --bounds " + std::string(kBoundsForm));
  }
  if (goal == GoalKind::kWeighted && given != goal) {
    throw InputError("--goal weighted needs --weights " + std::string(kWeightsForm));
  }
  if (given && given != goal) {
    throw InputError(std::string(*given == GoalKind::kBounded ? "--bounds" : "--weights") +
                     " does not go with --goal " + to_string(goal));
  }
  if (goal == GoalKind::kBounded) {
    return Goal::bounded(pose, parse_bounds(bounds, "--bounds"), frame_of(bounds_frame));
  }
  return Goal::weighted(pose, parse_weights(weights, "--weights"), frame_of(weights_frame));
}

}  // namespace screwik::cli
