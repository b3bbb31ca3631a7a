// screwik: inverse kinematics for serial robots from the command line.
//
// Exit codes: 0 success; 1 an input the command cannot use (robot, targets, values, backend
// names, settings, a one-off goal the backend cannot take), reported as one line on stderr; 2 a
// malformed command line; 3 `solve --pose` (or `--position`) printed its best result but did not
// reach the pose (a targets file's run exits 0: each result carries its status).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstddef>
#include <exception>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "screwik/backends.hpp"
#include "screwik/input_file.hpp"

namespace {

// One line on stderr, whatever the message holds.
int report_error(const std::string& message, int exit_code) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::cerr << "screwik: error: " << line << '\n';
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "screwik: inverse kinematics for serial robots (product of exponentials), with the NICCD "
      "solver and its peers behind one interface."};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every command");
  // Given before or after the command (fallthrough), and applied before the command runs.
  app.fallthrough();
  app.add_option_function<double>(
      "--max-input-mb",
      [](double mib) {
        // Written so that NaN fails too.
        if (!(mib >= 1e-6 && mib <= 1e6)) {
          throw CLI::ValidationError("--max-input-mb", "must be from 1e-6 to 1e6 MiB");
        }
        screwik::set_max_input_bytes(static_cast<std::size_t>(std::ceil(mib * 1048576.0)));
      },
      "the largest input file read, MiB (default: SCREWIK_MAX_INPUT_BYTES bytes when set, else " +
          std::to_string(screwik::kDefaultMaxInputBytes >> 20) + ")");
  // Explicit registration (no static self-registration a static link could drop).
  screwik::register_builtin_backends();
  int exit_code = 0;
  screwik::cli::add_fk_command(app, exit_code);
  screwik::cli::add_solve_command(app, exit_code);
  screwik::cli::add_backends_command(app, exit_code);
  screwik::cli::add_compare_command(app, exit_code);
  screwik::cli::add_trajectory_command(app, exit_code);
  screwik::cli::add_paper_command(app, exit_code);
  screwik::cli::add_info_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return report_error(std::string(e.what()) + " (run with --help for usage)",
                        screwik::cli::kExitUsageError);
  } catch (const std::exception& e) {
    return report_error(e.what(), screwik::cli::kExitInputError);
  }
  return exit_code;
}
