# The Orocos KDL backends ("kdl-nr-jl", "kdl-lma"), exported as screwik::kdl. orocos-kdl's CMake
# config gives a library name and include directories, not an imported target.
add_library(screwik_kdl src/kdl_chain.cpp src/kdl_backend.cpp)
add_library(screwik::kdl ALIAS screwik_kdl)
set_target_properties(screwik_kdl PROPERTIES EXPORT_NAME kdl OUTPUT_NAME screwik_kdl)
target_include_directories(screwik_kdl
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(screwik_kdl PUBLIC screwik::core PRIVATE ${orocos_kdl_LIBRARIES})
target_compile_options(screwik_kdl PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

screwik_install_component(kdl TARGETS screwik_kdl REQUIRES core LINK_ONLY_PACKAGES orocos_kdl)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
