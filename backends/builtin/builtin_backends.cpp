#include "screwik/backends.hpp"
#include "screwik/backends/native.hpp"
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
