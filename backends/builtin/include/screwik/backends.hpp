// Every backend that this build of screwik has, registered by one explicit call.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "screwik/registry.hpp"
#include "screwik/solver.hpp"

namespace screwik {

// Registers every built backend in `registry` (idempotent).
void register_builtin_backends(BackendRegistry& registry = BackendRegistry::global());

// Creates a backend by name from the global registry, registering the built-in backends first,
// with its options struct or key=value settings (checked now). Throws InputError listing every
// registered name when `name` is unknown, and naming the field for a bad option.
std::unique_ptr<Backend> make_backend(const std::string& name, const BackendOptions& options = {});

// A Solver from a chain written "a+b+c" (a single name is a chain of one), each backend made
// with the settings meant for it: an unscoped key ("stall_iterations") goes to every backend of
// the chain, each of which must know it; a scoped key ("lm.stall_iterations") to the backends of
// that name only, and the chain must have one. Throws InputError for an unknown name, an empty
// link, or a setting a backend does not take.
Solver make_solver(const std::string& chain, const BackendSettings& settings = {});

// The default solver chain: lm alone, with the Solver's restarts (every build has it). Chosen by
// measurement, see the README ("Backends").
std::string default_solver_chain();

// The backend libraries this build has: a subset of {"native", "ceres", "nlopt", "kdl"}.
std::vector<std::string> built_backend_libraries();

}  // namespace screwik
