// Reading an input file (a model, a URDF, a targets file, a path of poses) whole, within a size
// limit, with errors that say which file and why: missing, a directory, unreadable, too large.
//
// The limit keeps a wrong path (/dev/zero, a FIFO that never ends, a log file) from filling the
// memory before the parser can say it is not the right file: 64 MiB by default, far above any
// model and some 300,000 targets of a targets file.
#pragma once

#include <cstddef>
#include <string>

namespace screwik {

inline constexpr std::size_t kDefaultMaxInputBytes = std::size_t{64} << 20;

// The largest input file read: the value of set_max_input_bytes when one is set, else the
// environment variable SCREWIK_MAX_INPUT_BYTES (a whole number of bytes > 0) when it is set, else
// kDefaultMaxInputBytes. Throws InputError for a SCREWIK_MAX_INPUT_BYTES that is not such a
// number.
std::size_t max_input_bytes();

// Sets the limit for the whole process (the command line's --max-input-mb); 0 goes back to
// SCREWIK_MAX_INPUT_BYTES and the default.
void set_max_input_bytes(std::size_t bytes);

// The contents of `path`. Throws E (ModelError or InputError) with "cannot read <what> '<path>':
// <reason>" when the file does not exist, is a directory, cannot be read or holds more than
// max_input_bytes(). A regular file's size is checked before reading; anything else (a FIFO, a
// device) is read up to the limit, then refused.
template <class E>
std::string read_input_file(const std::string& path, const char* what);

}  // namespace screwik
