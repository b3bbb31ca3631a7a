#include "screwik/registry.hpp"

#include <algorithm>
#include <utility>

#include "screwik/error.hpp"

namespace screwik {

BackendRegistry& BackendRegistry::global() {
  static BackendRegistry registry;
  return registry;
}

void BackendRegistry::add(BackendInfo info, Factory factory) {
  std::lock_guard lock(mutex_);
  for (Entry& e : entries_) {
    if (e.info.name == info.name) {
      e = {std::move(info), std::move(factory)};
      return;
    }
  }
  entries_.push_back({std::move(info), std::move(factory)});
}

bool BackendRegistry::contains(const std::string& name) const {
  std::lock_guard lock(mutex_);
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const Entry& e) { return e.info.name == name; });
}

std::unique_ptr<Backend> BackendRegistry::make(const std::string& name,
                                               const BackendOptions& options) const {
  const Entry* found = nullptr;
  Entry entry;
  {
    std::lock_guard lock(mutex_);
    for (const Entry& e : entries_) {
      if (e.info.name == name) found = &e;
    }
    if (found != nullptr) entry = *found;
  }
  if (found != nullptr) return entry.factory(entry.info, options);
  const std::vector<BackendInfo> registered = list();
  std::string message = "unknown backend '" + name + "'; ";
  if (registered.empty()) {
    message +=
        "no backend is registered: call screwik::register_native_backends() "
        "(screwik::native) or screwik::register_builtin_backends() (screwik::backends) first";
  } else {
    message += "registered backends:";
    for (const BackendInfo& info : registered) message += " " + info.name;
  }
  throw InputError(message);
}

std::vector<BackendInfo> BackendRegistry::list() const {
  std::vector<BackendInfo> out;
  {
    std::lock_guard lock(mutex_);
    for (const Entry& e : entries_) out.push_back(e.info);
  }
  std::sort(out.begin(), out.end(),
            [](const BackendInfo& a, const BackendInfo& b) { return a.name < b.name; });
  return out;
}

std::unique_ptr<Backend> make_backend(const std::string& name, const BackendOptions& options) {
  return BackendRegistry::global().make(name, options);
}

std::vector<std::string> chain_names(const std::string& chain) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (true) {
    const std::size_t plus = chain.find('+', start);
    names.push_back(chain.substr(start, plus == std::string::npos ? plus : plus - start));
    if (names.back().empty()) {
      throw InputError("backend chain '" + chain + "' has an empty name (write a or a+b+c)");
    }
    if (plus == std::string::npos) return names;
    start = plus + 1;
  }
}

Solver make_solver(const std::string& chain, const BackendSettings& settings) {
  const std::vector<std::string> names = chain_names(chain);
  for (const auto& [key, value] : settings) {
    const std::size_t dot = key.find('.');
    if (dot == std::string::npos) continue;
    const std::string scope = key.substr(0, dot);
    if (std::find(names.begin(), names.end(), scope) == names.end()) {
      throw InputError("setting '" + key + "' is scoped to backend '" + scope +
                       "', which is not in the chain '" + chain + "'");
    }
  }
  std::vector<std::shared_ptr<const Backend>> backends;
  for (const std::string& name : names) {
    // Unscoped keys first, so that a scoped key overrides them for its backend.
    BackendSettings own;
    for (const auto& [key, value] : settings) {
      if (key.find('.') == std::string::npos) own[key] = value;
    }
    for (const auto& [key, value] : settings) {
      const std::size_t dot = key.find('.');
      if (dot == name.size() && key.compare(0, dot, name) == 0) own[key.substr(dot + 1)] = value;
    }
    backends.push_back(make_backend(name, BackendOptions(std::move(own))));
  }
  return Solver(std::move(backends));
}

std::string default_solver_chain() { return "lm"; }

}  // namespace screwik
