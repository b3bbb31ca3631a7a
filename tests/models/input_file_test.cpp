// The input size limit: a regular file over it is refused before it is read, a device or FIFO once
// the limit is read, and the limit comes from set_max_input_bytes, SCREWIK_MAX_INPUT_BYTES or the
// default, in that order.
#include "screwik/input_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "screwik/error.hpp"
#include "screwik/model_file.hpp"

namespace screwik {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr char kVariable[] = "SCREWIK_MAX_INPUT_BYTES";

// Each test starts and ends with no limit set and the variable unset.
class InputFile : public ::testing::Test {
 protected:
  void SetUp() override { reset(); }
  void TearDown() override { reset(); }
  static void reset() {
    set_max_input_bytes(0);
    ::unsetenv(kVariable);
  }
};

std::string file_of_size(std::size_t bytes) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("screwik_input_file_test_" + std::to_string(::getpid())))
                               .string();
  std::ofstream(path) << std::string(bytes, ' ');
  return path;
}

std::string read_error(const std::string& path) {
  try {
    read_input_file<InputError>(path, "test file");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return "";
}

TEST_F(InputFile, TheLimitIsSetThenFromTheEnvironmentThenTheDefault) {
  EXPECT_EQ(max_input_bytes(), std::size_t{64} << 20);
  ::setenv(kVariable, "1000", 1);
  EXPECT_EQ(max_input_bytes(), 1000u);
  set_max_input_bytes(2000);
  EXPECT_EQ(max_input_bytes(), 2000u);
  set_max_input_bytes(0);
  EXPECT_EQ(max_input_bytes(), 1000u);
  for (const char* bad : {"", "0", "-1", "1e6", "12 MB", "99999999999999999999999"}) {
    ::setenv(kVariable, bad, 1);
    try {
      max_input_bytes();
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(kVariable)) << bad;
    }
  }
}

TEST_F(InputFile, ARegularFileUpToTheLimitIsReadAndALargerOneRefused) {
  set_max_input_bytes(100);
  const std::string path = file_of_size(100);
  EXPECT_EQ(read_input_file<InputError>(path, "test file").size(), 100u);
  const std::string larger = file_of_size(101);
  EXPECT_THAT(read_error(larger),
              AllOf(HasSubstr("cannot read test file '" + larger + "'"), HasSubstr("101 bytes"),
                    HasSubstr("limit of 100 bytes"), HasSubstr(kVariable)));
  std::filesystem::remove(path);
}

// /dev/zero never ends: it is read up to the limit, then refused.
TEST_F(InputFile, ADeviceIsReadUpToTheLimitThenRefused) {
  ::setenv(kVariable, "100000", 1);
  EXPECT_THAT(read_error("/dev/zero"),
              AllOf(HasSubstr("/dev/zero"), HasSubstr("more than the limit of 100000 bytes")));
}

TEST_F(InputFile, ModelsAreReadWithinTheLimit) {
  set_max_input_bytes(10);
  const std::string path = file_of_size(11);
  try {
    load_robot(path);
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("model file"), HasSubstr("limit of 10 bytes")));
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace screwik
