#include "levenberg_marquardt_backend.hpp"
#include "native_backends.hpp"
#include "screwik/backends/niccd.hpp"

namespace screwik {

void register_niccd_backends(BackendRegistry& registry) {
  using namespace niccd;
  registry.add("nr", NewtonRaphsonBackend().description(),
               [] { return std::make_unique<NewtonRaphsonBackend>(); });
  registry.add("ccd", CcdBackend().description(), [] { return std::make_unique<CcdBackend>(); });
  registry.add("iccd", IccdBackend().description(), [] { return std::make_unique<IccdBackend>(); });
  registry.add("niccd", NiccdBackend().description(),
               [] { return std::make_unique<NiccdBackend>(); });
  registry.add("lm", LevenbergMarquardtBackend().description(),
               [] { return std::make_unique<LevenbergMarquardtBackend>(); });
}

}  // namespace screwik
