// The URDF entry points of a build without urdfdom (SCREWIK_WITH_URDF=OFF or urdfdom not found):
// they exist so that callers link either way, and say how to get URDF support.
#include "screwik/error.hpp"
#include "screwik/urdf.hpp"

namespace screwik {
namespace {

[[noreturn]] void fail(const std::string& source) {
  throw ModelError(source +
                   ": screwik was built without URDF support; install urdfdom (Debian: "
                   "liburdfdom-dev) and configure with -DSCREWIK_WITH_URDF=ON");
}

}  // namespace

Robot robot_from_urdf_text(std::string_view, const std::string&, const std::string&,
                           const std::string& source) {
  fail(source);
}

Robot load_urdf(const std::string& path, const std::string&, const std::string&) { fail(path); }

KinematicTree load_urdf_tree(const std::string& path) { fail(path); }

bool urdf_support_built() { return false; }

}  // namespace screwik
