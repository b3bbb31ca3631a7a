// What a benchmark report states about where it ran (docs/benchmark.md): the CPU, the
// number of hardware threads and the build type.
#pragma once

#include <string>

namespace screwik::cli {

// "Intel(R) Xeon(R) ... (2 threads)", from /proc/cpuinfo where it exists.
std::string machine_description();
// CMAKE_BUILD_TYPE of this build of the screwik command ("Release", …).
std::string build_type();

}  // namespace screwik::cli
