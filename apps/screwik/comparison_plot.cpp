#include "comparison_plot.hpp"

#include <sys/wait.h>

#include <csignal>
#include <cstdio>
#include <filesystem>

#include "screwik/error.hpp"
#include "screwik/output_file.hpp"

namespace screwik::cli {
namespace {

namespace fs = std::filesystem;

// Installed: <prefix>/bin/screwik and <prefix>/share/screwik/plot_compare.py. In a build tree:
// the script in the source tree.
fs::path plot_script() {
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed =
        executable.parent_path().parent_path() / SCREWIK_PLOT_SCRIPT_INSTALLED;
    if (fs::exists(installed)) return installed;
  }
  const fs::path source = SCREWIK_PLOT_SCRIPT_SOURCE;
  if (fs::exists(source)) return source;
  throw InputError(
      "--plot: cannot find plot_compare.py (looked beside the executable in "
      "../" SCREWIK_PLOT_SCRIPT_INSTALLED " and at " SCREWIK_PLOT_SCRIPT_SOURCE ")");
}

// For /bin/sh: 'text' with every ' written as '\''.
std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

void plot_comparison(const ComparisonReport& report, const std::vector<BackendRun>& runs,
                     const std::string& output_path) {
  nlohmann::ordered_json data = report_to_json(report);
  for (std::size_t b = 0; b < runs.size(); ++b) {
    nlohmann::ordered_json times = nlohmann::ordered_json::array();
    for (const TargetOutcome& outcome : runs[b].outcomes) times.push_back(outcome.time_us);
    data["backends"][b]["times_us"] = std::move(times);
  }
  // The script draws into the temporary file, which replaces output_path once it succeeded.
  OutputFile output(output_path);
  const std::string command = "/usr/bin/python3 " + shell_quoted(plot_script().string()) + " " +
                              shell_quoted(output.temporary_path().string());
  // A script that dies early must give an error message here, not a SIGPIPE.
  const auto previous_handler = std::signal(SIGPIPE, SIG_IGN);
  FILE* pipe = popen(command.c_str(), "w");
  if (!pipe) {
    std::signal(SIGPIPE, previous_handler);
    throw InputError("--plot: cannot run /usr/bin/python3");
  }
  const std::string text = data.dump();
  const bool written = std::fwrite(text.data(), 1, text.size(), pipe) == text.size();
  const int status = pclose(pipe);
  std::signal(SIGPIPE, previous_handler);
  if (!written || status != 0) {
    throw InputError("--plot: plot_compare.py failed (exit status " +
                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : status) +
                     "); it needs /usr/bin/python3 with matplotlib (Debian: python3-matplotlib)");
  }
  output.commit();
}

}  // namespace screwik::cli
