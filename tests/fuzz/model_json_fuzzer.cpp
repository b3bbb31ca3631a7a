// Fuzz target: the model-JSON parser (robot_from_json_text, screwik/model_file.hpp). Any input is
// a Robot or a ModelError; a Robot written back as JSON must parse to the same text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "screwik/error.hpp"
#include "screwik/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string written;
  try {
    written = screwik::robot_to_json_text(screwik::robot_from_json_text(text, "fuzz input"));
  } catch (const screwik::ModelError&) {
    return 0;
  }
  // A model that parsed once must round-trip: its own JSON is a valid model, written identically.
  if (screwik::robot_to_json_text(screwik::robot_from_json_text(written, "written")) != written) {
    std::abort();
  }
  return 0;
}
