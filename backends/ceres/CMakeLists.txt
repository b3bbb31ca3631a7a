# The Ceres backends ("ceres-lm", "ceres-dogleg"), exported as screwik::ceres.
add_library(screwik_ceres src/pose_residual.cpp src/ceres_backend.cpp)
add_library(screwik::ceres ALIAS screwik_ceres)
set_target_properties(screwik_ceres PROPERTIES EXPORT_NAME ceres OUTPUT_NAME screwik_ceres)
target_include_directories(screwik_ceres PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(screwik_ceres PUBLIC screwik::core PRIVATE Ceres::ceres)
target_compile_options(screwik_ceres PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

screwik_install_component(ceres TARGETS screwik_ceres REQUIRES core LINK_ONLY_PACKAGES Ceres)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
