#include "screwik/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "screwik/error.hpp"

namespace screwik {

OutputFile::OutputFile(std::filesystem::path path) : path_(std::move(path)) {
  const auto fail = [&](const std::string& reason) {
    return InputError("cannot write '" + path_.string() + "': " + reason);
  };
  std::error_code error;
  if (std::filesystem::is_directory(path_, error)) throw fail("it is a directory");
  // O_EXCL: a name no other process is writing; 0666 less the umask, as for the file itself.
  std::random_device entropy;
  for (int attempt = 0;; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, ".tmp-%08x", static_cast<unsigned>(entropy()));
    std::string name = ".";
    name.append(path_.stem().string()).append(suffix).append(path_.extension().string());
    temporary_ = path_.parent_path() / name;
    const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      break;
    }
    if (errno != EEXIST || attempt == 100) throw fail(std::strerror(errno));
  }
  stream_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!stream_) {
    std::filesystem::remove(temporary_, error);
    throw fail("cannot open the temporary file " + temporary_.string());
  }
}

OutputFile::~OutputFile() {
  if (committed_) return;
  stream_.close();
  std::error_code error;
  std::filesystem::remove(temporary_, error);
}

void OutputFile::commit() {
  stream_.close();
  if (stream_.fail()) throw InputError("failed writing '" + path_.string() + "'");
  std::error_code error;
  std::filesystem::rename(temporary_, path_, error);
  if (error) {
    throw InputError("cannot write '" + path_.string() + "': renaming " + temporary_.string() +
                     " over it: " + error.message());
  }
  committed_ = true;
}

}  // namespace screwik
