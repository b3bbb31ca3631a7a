// Writing an output file (a results JSON, a trajectory CSV, a targets file, a plot) so that it is
// never seen half-written: the text goes to a temporary file in the same folder, which is renamed
// over the destination once complete (a rename within one file system replaces the file in one
// step). An error, or a kill, before then leaves the old file as it was; a kill leaves the
// temporary file behind (".<stem>.tmp-<random><extension>", a hidden file beside it). Safe against
// a process that dies, not against a power loss: the file is not synced to the disk.
#pragma once

#include <filesystem>
#include <fstream>
#include <ostream>

namespace screwik {

class OutputFile {
 public:
  // Creates the temporary file beside `path`. Throws InputError naming `path` when it cannot.
  explicit OutputFile(std::filesystem::path path);
  // Removes the temporary file unless commit() has run.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // Writes into the temporary file.
  std::ostream& stream() { return stream_; }
  // The temporary file, for a program that writes it itself (a plot script) instead of stream().
  // It keeps the destination's extension, from which such a program may choose the format.
  const std::filesystem::path& temporary_path() const { return temporary_; }
  const std::filesystem::path& path() const { return path_; }

  // Closes the stream and renames the temporary file over `path`. Throws InputError naming `path`
  // when a write failed or the rename does (the old file is then kept).
  void commit();

 private:
  std::filesystem::path path_, temporary_;
  std::ofstream stream_;
  bool committed_ = false;
};

}  // namespace screwik
