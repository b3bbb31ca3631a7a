// Runs the built `screwik` executable and captures its exit code, stdout and stderr.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace screwik::test {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// `screwik arguments…`, each argument passed as one word (no shell expansion).
ProcessResult run_screwik(const std::vector<std::string>& arguments);

// A fresh directory for the current test's files.
std::filesystem::path test_directory();

void write_file(const std::filesystem::path& path, const std::string& text);
std::string read_file(const std::filesystem::path& path);

// Lines of `text` without their line breaks.
std::vector<std::string> lines_of(const std::string& text);

// The default a command's --help shows for `option` ("--max-restarts INT=100" gives "100"), or
// "" when it shows none.
std::string help_default(const std::string& help, const std::string& option);

}  // namespace screwik::test
