// The native backends' header under its name before it held lm as well: kept for one release.
#pragma once

#include "screwik/backends/native.hpp"

namespace screwik {

[[deprecated("use register_native_backends")]] inline void register_niccd_backends(
    BackendRegistry& registry) {
  register_native_backends(registry);
}

}  // namespace screwik
