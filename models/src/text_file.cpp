#include "text_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "screwik/error.hpp"

namespace screwik {

template <class E>
std::string read_text_file(const std::string& path, const char* what) {
  const auto fail = [&](const std::string& reason) {
    return E(std::string("cannot read ") + what + " '" + path + "': " + reason);
  };
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw fail("it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail(std::strerror(errno));
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw fail("a read error");
  return std::move(buffer).str();
}

template std::string read_text_file<ModelError>(const std::string&, const char*);
template std::string read_text_file<InputError>(const std::string&, const char*);

}  // namespace screwik
