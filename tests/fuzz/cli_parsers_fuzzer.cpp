// Fuzz target: the screwik command's parsers of numbers and poses (apps/screwik/number_list.hpp,
// target_pose.hpp), of the solver flags (solver_flags.hpp, with the backend settings they
// hand to make_checked_solver) and of the bounded and weighted goal flags (log_goal_flags.hpp). The
// first byte chooses the parser; the rest is its text. Any input is a value or an InputError
// (CLI::ParseError for the flags), and what they accept is valid.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "log_goal_flags.hpp"
#include "number_list.hpp"
#include "screwik/backends.hpp"
#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "solver_flags.hpp"
#include "target_pose.hpp"

namespace {

const screwik::Robot& robot() {
  static const screwik::Robot ur5 = [] {
    screwik::register_builtin_backends();
    return screwik::builtin_robot("ur5");
  }();
  return ur5;
}

void numbers_and_pose(const std::string& text, bool orthonormalize) {
  screwik::AcceptedPose accepted;
  try {
    const std::vector<double> values = screwik::cli::parse_number_list(text, "--pose");
    for (double value : values) {
      if (!std::isfinite(value)) std::abort();
    }
    accepted = screwik::cli::pose_from_position_quaternion(values, orthonormalize);
  } catch (const screwik::InputError&) {
    return;
  }
  // What the parser accepts is a rigid transform: it passes accept_target_pose's own check
  // unchanged (an InputError here escapes, and is a finding).
  if (screwik::accept_target_pose(accepted.pose, false, "again").pose != accepted.pose) {
    std::abort();
  }
}

// The text split at newlines, so that a value may contain spaces.
std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> args;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    args.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return args;
}

// The text as the arguments of a command with the solver flags (lines), the first argument being
// the backend chain.
void solver_flags(const std::string& text) {
  const std::vector<std::string> args = lines(text);
  CLI::App command("fuzz");
  screwik::cli::SolverFlags flags;
  flags.add_to(command, "random restarts");
  const std::string chain = args.front();
  std::vector<std::string> reversed(args.rbegin(), args.rend() - 1);  // CLI11 parses from the back
  try {
    command.parse(reversed);
  } catch (const CLI::ParseError&) {
    return;
  }
  const screwik::SolverOptions options = flags.options(1e-9, std::nullopt);
  if (options.max_iterations < 0 || options.max_restarts < 0) std::abort();
  try {
    screwik::cli::make_checked_solver(chain, robot(), flags.backend_settings());
  } catch (const screwik::InputError&) {
  }
}

// The text as the arguments of a command with the bounded and weighted goal flags (lines): the
// goal they make, if any, has bounds >= 0 (or inf) and finite weights >= 0, not all free.
void log_goal_flags(const std::string& text) {
  const std::vector<std::string> args = lines(text);
  CLI::App command("fuzz");
  screwik::cli::LogGoalFlags flags;
  flags.add_to(command);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses from the back
  try {
    command.parse(reversed);
    const std::optional<screwik::GoalKind> kind = flags.kind();
    if (!kind) return;
    const screwik::Goal goal = flags.make(*kind, Eigen::Matrix4d::Identity());
    for (int k = 0; k < 6; ++k) {
      if (!(goal.bounds()[k] >= 0.0) || !(goal.weights()[k] >= 0.0) ||
          !std::isfinite(goal.weights()[k])) {
        std::abort();
      }
    }
    if (goal.weights().isZero()) std::abort();
  } catch (const CLI::ParseError&) {
  } catch (const screwik::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  robot();
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 4) {
    case 0:
    case 1:
      numbers_and_pose(text, data[0] % 4 == 1);
      break;
    case 2:
      try {
        screwik::cli::parse_joint_values(text, robot(), "--seed");
      } catch (const screwik::InputError&) {
      }
      break;
    default:
      // 3 mod 8: the solver flags; 7 mod 8: the bounded and weighted goal flags.
      if (data[0] / 4 % 2 == 0) {
        solver_flags(text);
      } else {
        log_goal_flags(text);
      }
  }
  return 0;
}
