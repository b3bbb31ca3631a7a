// Output files: written whole or not at all. The text goes to a temporary file beside the
// destination, which replaces it on commit; without a commit (an error on the way) the old file
// stays as it was and the temporary file is removed.
#include "screwik/output_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "screwik/error.hpp"

namespace screwik {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path fresh_directory(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("screwik_output_file_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string contents(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t files_in(const fs::path& dir) {
  std::size_t count = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++count;
  return count;
}

TEST(OutputFile, CommitReplacesTheOldFileAndLeavesNothingElse) {
  const fs::path dir = fresh_directory("commit");
  std::ofstream(dir / "out.csv") << "old\n";
  OutputFile out(dir / "out.csv");
  EXPECT_EQ(out.temporary_path().parent_path(), dir);
  EXPECT_EQ(out.temporary_path().extension(), ".csv");
  out.stream() << "new\n";
  EXPECT_EQ(contents(dir / "out.csv"), "old\n");  // not yet
  out.commit();
  EXPECT_EQ(contents(dir / "out.csv"), "new\n");
  EXPECT_EQ(files_in(dir), 1u);
}

TEST(OutputFile, AFailureBeforeTheCommitKeepsTheOldFile) {
  const fs::path dir = fresh_directory("failure");
  std::ofstream(dir / "out.json") << "old\n";
  try {
    OutputFile out(dir / "out.json");
    out.stream() << "half of it";
    throw std::runtime_error("the run failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(contents(dir / "out.json"), "old\n");
  EXPECT_EQ(files_in(dir), 1u);
}

TEST(OutputFile, AFolderThatCannotBeWrittenIsAnInputErrorNamingThePath) {
  const fs::path dir = fresh_directory("missing");
  try {
    OutputFile out(dir / "no" / "such" / "out.svg");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir / "no" / "such" / "out.svg").string()));
  }
  EXPECT_THROW(OutputFile{dir}, InputError);  // a directory
}

}  // namespace
}  // namespace screwik
