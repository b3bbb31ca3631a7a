// Backends by name. Each backend library exposes an explicit registration function (no static
// self-registration, which a static link can silently drop): register_native_backends()
// (screwik/backends/native.hpp, target screwik::native) registers the native solvers alone,
// register_builtin_backends() (screwik/backends.hpp, screwik::backends) every backend built.
// The by-name functions below are in the core, so that a consumer of screwik::native alone can
// use them; they make what was registered in BackendRegistry::global() before they are called.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "screwik/backend.hpp"
#include "screwik/backend_options.hpp"
#include "screwik/solver.hpp"

namespace screwik {

class BackendRegistry {
 public:
  // Makes the backend registered as `info` with `options` (throws InputError for bad options).
  using Factory =
      std::function<std::unique_ptr<Backend>(const BackendInfo& info, const BackendOptions&)>;

  // The process-wide registry: one instance, also when screwik is built as shared libraries
  // (defined in screwik::core only).
  static BackendRegistry& global();

  // Registers (or replaces) a backend. Thread-safe.
  void add(BackendInfo info, Factory factory);
  // Registers backend class T, made as T(info, options, args...); args are copied into the
  // factory. The registration line is the one place that names the backend.
  template <class T, class... Args>
  void add(std::string name, std::string description, Args... args) {
    add(BackendInfo{std::move(name), std::move(description)},
        [=](const BackendInfo& info, const BackendOptions& options) {
          return std::make_unique<T>(info, options, args...);
        });
  }
  bool contains(const std::string& name) const;
  // Throws InputError listing every registered name when `name` is unknown (saying what to
  // register when nothing is), and the backend's InputError naming the field for options it does
  // not take.
  std::unique_ptr<Backend> make(const std::string& name, const BackendOptions& options = {}) const;
  // Sorted by name.
  std::vector<BackendInfo> list() const;

 private:
  struct Entry {
    BackendInfo info;
    Factory factory;
  };
  std::vector<Entry> entries_;
  mutable std::mutex mutex_;
};

// Makes a backend by name from BackendRegistry::global() with its options struct or key=value
// settings (checked now). Throws InputError as BackendRegistry::make does.
std::unique_ptr<Backend> make_backend(const std::string& name, const BackendOptions& options = {});

// The backend names of a chain written "a+b+c". Throws InputError for an empty name.
std::vector<std::string> chain_names(const std::string& chain);

// A Solver from a chain written "a+b+c" (a single name is a chain of one) of backends of
// BackendRegistry::global(), each made with the settings meant for it: an unscoped key
// ("stall_iterations") goes to every backend of the chain, each of which must know it; a scoped
// key ("lm.stall_iterations") to the backends of that name only, and the chain must have one.
// Throws InputError for an unknown name, an empty link, or a setting a backend does not take.
Solver make_solver(const std::string& chain, const BackendSettings& settings = {});

// The default solver chain: lm alone, with the Solver's restarts (a native backend, so every
// build has it). Chosen by measurement, see the README ("Backends").
std::string default_solver_chain();

}  // namespace screwik
