// Fuzz target: the targets-file reader (read_target_file, screwik/target_file.hpp), for the UR5
// (6 joints). The first byte chooses --orthonormalize; the rest is the file. Any input is a
// TargetFile of rigid transforms or an InputError.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "screwik/error.hpp"
#include "screwik/model_file.hpp"
#include "screwik/target_file.hpp"

namespace {

// The reader takes a path: the input goes into an in-memory file, rewritten for every input.
class MemoryFile {
 public:
  MemoryFile() : fd_(memfd_create("targets.json", 0)) {
    if (fd_ < 0) std::abort();
  }
  std::string write(const std::uint8_t* data, std::size_t size) {
    if (ftruncate(fd_, 0) != 0 || pwrite(fd_, data, size, 0) != static_cast<ssize_t>(size)) {
      std::abort();
    }
    return "/proc/self/fd/" + std::to_string(fd_);
  }

 private:
  int fd_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const screwik::Robot robot = screwik::builtin_robot("ur5");
  static MemoryFile file;
  if (size == 0) return 0;
  const bool orthonormalize = (data[0] & 1) != 0;
  const std::string path = file.write(data + 1, size - 1);
  screwik::TargetFile read;
  try {
    read = screwik::read_target_file(path, robot, orthonormalize);
  } catch (const screwik::InputError&) {
    return 0;
  }
  // The reader's contract: every pose it returns passes its own check unchanged (an InputError
  // here escapes, and is a finding).
  for (const screwik::Target& target : read.targets) {
    if (screwik::accept_target_pose(target.pose, false, "again").pose != target.pose) std::abort();
    if (target.seed && target.seed->size() != robot.dof()) std::abort();
  }
  return 0;
}
