# The native solvers: the paper's nr, ccd, iccd, niccd, and lm. Depends on the core only.
add_library(screwik_niccd
  src/joint_groups.cpp
  src/native_workspace.cpp
  src/coordinate_descent.cpp
  src/newton_step.cpp
  src/iccd_pass.cpp
  src/native_backend.cpp
  src/newton_raphson_backend.cpp
  src/ccd_backend.cpp
  src/iccd_backend.cpp
  src/niccd_backend.cpp
  src/levenberg_marquardt_backend.cpp
  src/niccd_registration.cpp)
add_library(screwik::niccd ALIAS screwik_niccd)
set_target_properties(screwik_niccd PROPERTIES EXPORT_NAME niccd OUTPUT_NAME screwik_niccd)
target_include_directories(screwik_niccd
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(screwik_niccd PUBLIC screwik::core)
target_compile_options(screwik_niccd PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

install(TARGETS screwik_niccd EXPORT screwikTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
