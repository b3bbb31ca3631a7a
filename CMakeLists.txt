cmake_minimum_required(VERSION 3.20)
project(screwik VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SCREWIK_WITH_CERES "Build the Ceres backend" ON)
option(SCREWIK_WITH_NLOPT "Build the NLopt backend" ON)
option(SCREWIK_WITH_KDL "Build the KDL backend" ON)
option(SCREWIK_WITH_URDF "Build URDF loading (urdfdom)" ON)
option(SCREWIK_BUILD_APPS "Build the screwik command" ON)
option(SCREWIK_BUILD_TESTS "Build the tests" ON)
option(SCREWIK_BUILD_BENCHMARKS "Build the Google Benchmark target" ON)
option(SCREWIK_BUILD_PYTHON "Build the Python package (when pybind11 is found)" ON)
option(SCREWIK_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; scripts/fuzz.sh)" OFF)
option(SCREWIK_USE_CCACHE "Compile through ccache when it is installed" ON)

# ccache lets the package tests' nested builds (tests/package) reuse this build's objects: a
# library's sources compile with the same command whether it is static or shared (DEFINE_SYMBOL
# is cleared in cmake/ScrewikComponent.cmake, and every object is PIC).
if(SCREWIK_USE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(SCREWIK_CCACHE_PROGRAM ccache)
  if(SCREWIK_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${SCREWIK_CCACHE_PROGRAM})
  endif()
endif()

include(GNUInstallDirs)
include(cmake/ScrewikComponent.cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(core)
add_subdirectory(models)
add_subdirectory(backends)
if(SCREWIK_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(SCREWIK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SCREWIK_BUILD_PYTHON)
  # /usr/bin/python3 first: Debian's interpreter is the one the package is built and tested for.
  find_program(Python3_EXECUTABLE python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(WARNING "pybind11 or the Python headers not found: the Python package is not built "
                    "(SCREWIK_BUILD_PYTHON=OFF to silence)")
  endif()
endif()
if(SCREWIK_BUILD_TESTS OR SCREWIK_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

# The installed package: one export file per component (cmake/ScrewikComponent.cmake), loaded by
# screwikConfig.cmake only when requested.
screwik_component_table(SCREWIK_COMPONENT_TABLE)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/screwikConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/screwikConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/screwik)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/screwikConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/screwikConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/screwikConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/screwik)
