# The native solvers: the paper's nr, ccd, iccd, niccd, and lm. Depends on the core only.
add_library(screwik_native
  src/joint_groups.cpp
  src/native_workspace.cpp
  src/coordinate_descent.cpp
  src/newton_step.cpp
  src/iccd_pass.cpp
  src/native_backend.cpp
  src/native_options.cpp
  src/newton_raphson_backend.cpp
  src/ccd_backend.cpp
  src/iccd_backend.cpp
  src/niccd_backend.cpp
  src/levenberg_marquardt_backend.cpp
  src/joint_decomposition.cpp
  src/native_registration.cpp)
add_library(screwik::native ALIAS screwik_native)
set_target_properties(screwik_native PROPERTIES EXPORT_NAME native OUTPUT_NAME screwik_native)
target_include_directories(screwik_native
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(screwik_native PUBLIC screwik::core)
target_compile_options(screwik_native PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The library's name before it held lm as well: kept for one release.
add_library(screwik_niccd INTERFACE)
add_library(screwik::niccd ALIAS screwik_niccd)
set_target_properties(screwik_niccd PROPERTIES EXPORT_NAME niccd)
target_link_libraries(screwik_niccd INTERFACE screwik::native)

# The installed component "native": both targets, nothing beyond the core.
screwik_install_component(native TARGETS screwik_native screwik_niccd REQUIRES core)
