# A planner that needs the native solvers only: the installed package's component "native",
# configured by the package test on a machine where Ceres, NLopt, KDL and urdfdom cannot be found
# (-DCMAKE_DISABLE_FIND_PACKAGE_<name>=ON), so that nothing else of screwik may ask for them.
cmake_minimum_required(VERSION 3.20)
project(screwik_native_consumer LANGUAGES CXX)

find_package(screwik CONFIG REQUIRED COMPONENTS native)
# The native library's name of the previous release, kept for one release.
if(NOT TARGET screwik::niccd)
  message(FATAL_ERROR "find_package(screwik COMPONENTS native) did not define screwik::niccd")
endif()
foreach(target screwik::models screwik::ceres screwik::nlopt screwik::kdl screwik::backends)
  if(TARGET ${target})
    message(FATAL_ERROR "find_package(screwik COMPONENTS native) defined ${target}")
  endif()
endforeach()

add_executable(screwik_lm_consumer main.cpp)
target_link_libraries(screwik_lm_consumer PRIVATE screwik::native)
# Installed, it finds a shared screwik by the RPATH of its link directories.
set_target_properties(screwik_lm_consumer PROPERTIES INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS screwik_lm_consumer)
