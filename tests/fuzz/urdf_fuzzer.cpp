// Fuzz target: the URDF loader from text (robot_from_urdf_text, screwik/urdf.hpp), with the
// default chain (root link to its only leaf). Any input is a Robot or a ModelError, without leaks
// (urdfdom's own are listed in tests/sanitizers/lsan.supp).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "screwik/error.hpp"
#include "screwik/urdf.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  try {
    screwik::robot_from_urdf_text(xml, "", "", "fuzz input");
  } catch (const screwik::ModelError&) {
  }
  return 0;
}
