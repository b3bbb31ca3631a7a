#include <algorithm>

#include "screwik/backends.hpp"
#include "screwik/backends/native.hpp"
#include "screwik/error.hpp"
#ifdef SCREWIK_HAVE_CERES
#include "screwik/backends/ceres.hpp"
#endif
#ifdef SCREWIK_HAVE_NLOPT
#include "screwik/backends/nlopt.hpp"
#endif
#ifdef SCREWIK_HAVE_KDL
#include "screwik/backends/kdl.hpp"
#endif

namespace screwik {

void register_builtin_backends(BackendRegistry& registry) {
  register_native_backends(registry);
#ifdef SCREWIK_HAVE_CERES
  register_ceres_backends(registry);
#endif
#ifdef SCREWIK_HAVE_NLOPT
  register_nlopt_backends(registry);
#endif
#ifdef SCREWIK_HAVE_KDL
  register_kdl_backends(registry);
#endif
}

std::unique_ptr<Backend> make_backend(const std::string& name, const BackendOptions& options) {
  static const bool registered = (register_builtin_backends(), true);
  (void)registered;
  return BackendRegistry::global().make(name, options);
}

namespace {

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

}  // namespace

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

std::vector<std::string> built_backend_libraries() {
  std::vector<std::string> libraries = {"native"};
#ifdef SCREWIK_HAVE_CERES
  libraries.emplace_back("ceres");
#endif
#ifdef SCREWIK_HAVE_NLOPT
  libraries.emplace_back("nlopt");
#endif
#ifdef SCREWIK_HAVE_KDL
  libraries.emplace_back("kdl");
#endif
  return libraries;
}

}  // namespace screwik
