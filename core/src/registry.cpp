#include "screwik/registry.hpp"

#include <algorithm>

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
  std::string message = "unknown backend '" + name + "'; registered backends:";
  for (const BackendInfo& info : list()) message += " " + info.name;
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

}  // namespace screwik
