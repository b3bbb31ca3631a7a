// Reading a whole input file (a model, a URDF, a targets file) with errors that say which file and
// why: missing, a directory, unreadable.
#pragma once

#include <string>

namespace screwik {

// The contents of `path`. Throws E (ModelError or InputError) with "cannot read <what> '<path>':
// <reason>" when the file does not exist, is a directory or cannot be read.
template <class E>
std::string read_text_file(const std::string& path, const char* what);

}  // namespace screwik
