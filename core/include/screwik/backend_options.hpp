// How a backend is configured when it is made: with its own typed options struct (for example
// LevenbergMarquardtOptions, screwik/backends/native.hpp), or with key=value settings — the
// command line's --set — that the backend parses into that struct once. Either way the backend
// checks the values when it is made and throws InputError naming the field.
#pragma once

#include <any>
#include <map>
#include <string>
#include <type_traits>
#include <utility>

namespace screwik {

// key=value settings, by key.
using BackendSettings = std::map<std::string, std::string>;

class BackendOptions {
 public:
  // Every option at its documented default.
  BackendOptions() = default;
  // Settings to parse into the backend's options struct; an unknown key is an InputError.
  BackendOptions(BackendSettings settings) : settings_(std::move(settings)) {}
  // A backend's own options struct; a backend given another type throws InputError.
  template <class Options>
  requires(!std::is_convertible_v<Options, BackendSettings>) BackendOptions(Options options)
      : typed_(std::move(options)) {}

  const BackendSettings& settings() const { return settings_; }
  const std::any& typed() const { return typed_; }

 private:
  BackendSettings settings_;
  std::any typed_;
};

}  // namespace screwik
