#include "screwik/length_unit.hpp"

#include <array>
#include <utility>

namespace screwik {
namespace {

constexpr std::array<std::pair<std::string_view, double>, 8> kUnits = {{{"m", 1.0},
                                                                        {"dm", 1e-1},
                                                                        {"cm", 1e-2},
                                                                        {"mm", 1e-3},
                                                                        {"um", 1e-6},
                                                                        {"\u00b5m", 1e-6},
                                                                        {"in", 0.0254},
                                                                        {"ft", 0.3048}}};

}  // namespace

std::optional<double> metres_per_unit(std::string_view unit) {
  for (const auto& [name, metres] : kUnits) {
    if (name == unit) return metres;
  }
  return std::nullopt;
}

const char* known_length_units() { return "m, dm, cm, mm, um, in, ft"; }

}  // namespace screwik
