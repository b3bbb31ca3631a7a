// The verbs of the `screwik` command. Each adds its subcommand to the application; when that
// subcommand is chosen its callback runs it and stores the process exit code in `exit_code`.
// User errors are thrown (screwik::InputError, screwik::ModelError) and reported by main().
#pragma once

#include <CLI/CLI.hpp>

namespace screwik::cli {

// The exit codes (main.cpp documents them all): 0 success, 1 an input the command cannot use, 2 a
// malformed command line, 3 `solve --pose` did not reach its pose (the result says why).
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitInputError = 1;
inline constexpr int kExitUsageError = 2;
inline constexpr int kExitPoseNotReached = 3;

void add_fk_command(CLI::App& app, int& exit_code);
void add_solve_command(CLI::App& app, int& exit_code);
void add_backends_command(CLI::App& app, int& exit_code);
void add_compare_command(CLI::App& app, int& exit_code);
void add_trajectory_command(CLI::App& app, int& exit_code);
void add_paper_command(CLI::App& app, int& exit_code);
void add_info_command(CLI::App& app, int& exit_code);

}  // namespace screwik::cli
