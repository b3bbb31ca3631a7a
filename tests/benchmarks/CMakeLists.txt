# Micro-benchmarks of the evaluation hot path and of whole native solves (Google Benchmark). Not a ctest test: run
# <build>/tests/benchmarks/screwik_benchmarks, in a Release build.
if(SCREWIK_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(screwik_benchmarks kinematics_benchmark.cpp solve_benchmark.cpp
      batch_benchmark.cpp selection_benchmark.cpp)
    target_link_libraries(screwik_benchmarks PRIVATE screwik_test_support screwik::backends
      benchmark::benchmark_main)
    target_compile_definitions(screwik_benchmarks PRIVATE
      SCREWIK_URDF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../models/urdf")
  else()
    message(WARNING "Google Benchmark not found: screwik_benchmarks is not built "
                    "(SCREWIK_BUILD_BENCHMARKS=OFF to silence)")
  endif()
endif()
