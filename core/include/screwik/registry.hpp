// Backends by name. Each backend library exposes an explicit registration function (no static
// self-registration, which a static link can silently drop); screwik::register_builtin_backends()
// (screwik/backends.hpp) calls every one that was built.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "screwik/backend.hpp"
#include "screwik/backend_options.hpp"

namespace screwik {

class BackendRegistry {
 public:
  // Makes the backend registered as `info` with `options` (throws InputError for bad options).
  using Factory =
      std::function<std::unique_ptr<Backend>(const BackendInfo& info, const BackendOptions&)>;

  // The process-wide registry.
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
  // Throws InputError listing every registered name when `name` is unknown, and the backend's
  // InputError naming the field for options it does not take.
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

}  // namespace screwik
