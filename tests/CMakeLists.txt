# Tests mirror the source folders. Each test executable links GoogleTest's main.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(screwik_test_support STATIC support/paper_reference.cpp support/random_robots.cpp
  support/ur_analytic_ik.cpp)
target_include_directories(screwik_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(screwik_test_support PUBLIC screwik::core screwik::models
  PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(screwik_test_support PUBLIC
  SCREWIK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The counting allocator, for the executables that prove the hot path allocates nothing.
add_library(screwik_allocation_counter OBJECT support/allocation_counter.cpp)
target_include_directories(screwik_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The conformance suite every backend passes (support/backend_conformance.hpp), an OBJECT library
# so that its TEST_Ps are linked into each executable that instantiates them.
add_library(screwik_backend_conformance OBJECT support/backend_conformance.cpp)
target_link_libraries(screwik_backend_conformance PUBLIC screwik_test_support screwik::backends
  screwik::models GTest::gtest)

# The main of the tests that make backends by name: it calls register_builtin_backends() first.
add_library(screwik_builtin_backends_main OBJECT support/builtin_backends_main.cpp)
target_link_libraries(screwik_builtin_backends_main PUBLIC screwik::backends GTest::gtest)

# screwik_add_test(NAME [BUILTIN_BACKENDS] SOURCES a.cpp b.cpp LIBS lib…): one executable, its
# tests discovered. BUILTIN_BACKENDS: linked with screwik::backends, every built backend registered
# before the tests run (else GoogleTest's main).
function(screwik_add_test name)
  cmake_parse_arguments(T "BUILTIN_BACKENDS" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(T_BUILTIN_BACKENDS)
    set(main screwik_builtin_backends_main)
  else()
    set(main GTest::gtest_main)
  endif()
  target_link_libraries(${name} PRIVATE screwik_test_support ${T_LIBS} GTest::gtest ${main})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(dir core models backends backends/native backends/extension backends/ceres backends/nlopt backends/kdl core/solver apps package benchmarks)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
