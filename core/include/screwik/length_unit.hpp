// The length units screwik knows by name, for converting a model's lengths to metres.
#pragma once

#include <optional>
#include <string_view>

namespace screwik {

// Metres in one `unit`: "m", "dm", "cm", "mm", "um" or "µm", "in", "ft"; nullopt for any other.
std::optional<double> metres_per_unit(std::string_view unit);

// The known names, for messages: "m, dm, cm, mm, um, in, ft".
const char* known_length_units();

}  // namespace screwik
