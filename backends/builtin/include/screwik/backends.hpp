// Every backend that this build of screwik has, registered by one explicit call (target
// screwik::backends). make_backend, make_solver and default_solver_chain (screwik/registry.hpp,
// included here) make what was registered; a consumer of screwik::native alone calls
// register_native_backends() (screwik/backends/native.hpp) instead.
#pragma once

#include <string>
#include <vector>

#include "screwik/registry.hpp"

namespace screwik {

// Registers every built backend in `registry` (idempotent). Call it once before making backends
// by name: nothing registers itself, since a static link can drop self-registering objects.
void register_builtin_backends(BackendRegistry& registry = BackendRegistry::global());

// The backend libraries this build has: a subset of {"native", "ceres", "nlopt", "kdl"}.
std::vector<std::string> built_backend_libraries();

}  // namespace screwik
