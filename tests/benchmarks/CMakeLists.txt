# Micro-benchmarks of the evaluation hot path and of whole native solves (Google Benchmark). Not a ctest test: run
# <build>/tests/benchmarks/screwik_benchmarks, in a Release build.
if(SCREWIK_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(screwik_benchmarks kinematics_benchmark.cpp solve_benchmark.cpp batch_benchmark.cpp)
    target_link_libraries(screwik_benchmarks PRIVATE screwik_test_support screwik::backends
      benchmark::benchmark_main)
  else()
    message(WARNING "Google Benchmark not found: screwik_benchmarks is not built "
                    "(SCREWIK_BUILD_BENCHMARKS=OFF to silence)")
  endif()
endif()
