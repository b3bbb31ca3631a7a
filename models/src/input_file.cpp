#include "screwik/input_file.hpp"

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "screwik/error.hpp"

namespace screwik {
namespace {

constexpr char kLimitVariable[] = "SCREWIK_MAX_INPUT_BYTES";

std::atomic<std::size_t> limit_set{0};  // 0: none set

}  // namespace

std::size_t max_input_bytes() {
  if (const std::size_t set = limit_set.load()) return set;
  const char* text = std::getenv(kLimitVariable);
  if (text == nullptr) return kDefaultMaxInputBytes;
  const std::string_view digits(text);
  std::size_t bytes = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), bytes);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() ||
      bytes == 0) {
    throw InputError(std::string(kLimitVariable) + "='" + std::string(digits) +
                     "' is not a whole number of bytes > 0");
  }
  return bytes;
}

void set_max_input_bytes(std::size_t bytes) { limit_set.store(bytes); }

template <class E>
std::string read_input_file(const std::string& path, const char* what) {
  const auto fail = [&](const std::string& reason) {
    return E(std::string("cannot read ") + what + " '" + path + "': " + reason);
  };
  const std::size_t limit = max_input_bytes();
  // `held`: "1000 bytes, more " or "more ".
  const auto too_large = [&](const std::string& held) {
    return fail("it holds " + held + "than the limit of " + std::to_string(limit) + " bytes (" +
                kLimitVariable + " or the command line's --max-input-mb raise it)");
  };
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status)) throw fail("it is a directory");
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (!error && size > limit) throw too_large(std::to_string(size) + " bytes, more ");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail(std::strerror(errno));
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    const auto count = static_cast<std::size_t>(in.gcount());
    if (count > limit - text.size()) throw too_large("more ");
    text.append(chunk, count);
  }
  if (in.bad()) throw fail("a read error");
  return text;
}

template std::string read_input_file<ModelError>(const std::string&, const char*);
template std::string read_input_file<InputError>(const std::string&, const char*);

}  // namespace screwik
