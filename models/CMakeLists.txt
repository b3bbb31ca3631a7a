# Models: the JSON model format, the built-in robots (embedded at build time), URDF loading.
set(SCREWIK_BUILTIN_ROBOT_NAMES 3r scara 3p ur5 stanford wam7r)
set(SCREWIK_BUILTIN_ROBOTS "")
foreach(robot IN LISTS SCREWIK_BUILTIN_ROBOT_NAMES)
  set(file ${CMAKE_CURRENT_SOURCE_DIR}/robots/${robot}.json)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} text)
  string(APPEND SCREWIK_BUILTIN_ROBOTS "    {\"${robot}\", R\"screwik_json(${text})screwik_json\"},\n")
endforeach()
configure_file(src/builtin_robots.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_robots.cpp @ONLY)

# URDF loading needs urdfdom (Debian: liburdfdom-dev). Without it the URDF functions exist but
# throw a ModelError saying how to get them (src/urdf_unsupported.cpp).
set(urdf_built OFF)
set(urdf_source src/urdf_unsupported.cpp)
set(link_only_packages "nlohmann_json 3")
if(SCREWIK_WITH_URDF)
  find_package(urdfdom QUIET)
  if(TARGET urdfdom::urdfdom_model)
    set(urdf_built ON)
    set(urdf_source src/urdf.cpp)
    list(APPEND link_only_packages urdfdom)
  else()
    message(WARNING "urdfdom not found: URDF loading is not built (SCREWIK_WITH_URDF=OFF to silence)")
  endif()
else()
  message(STATUS "SCREWIK_WITH_URDF=OFF: URDF loading is not built")
endif()

add_library(screwik_models src/model_file.cpp src/robot_info.cpp src/sha256.cpp src/target_file.cpp src/located_json.cpp
  src/input_file.cpp src/output_file.cpp
  ${urdf_source}
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_robots.cpp)
add_library(screwik::models ALIAS screwik_models)
set_target_properties(screwik_models PROPERTIES EXPORT_NAME models OUTPUT_NAME screwik_models)
target_include_directories(screwik_models
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(screwik_models PUBLIC screwik::core PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(screwik_models PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
if(urdf_built)
  # PRIVATE: no urdfdom header is public. A static screwik_models still hands the link
  # dependency on to its consumers, hence LINK_ONLY_PACKAGES below.
  target_link_libraries(screwik_models PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge)
endif()

screwik_install_component(models TARGETS screwik_models REQUIRES core
  LINK_ONLY_PACKAGES ${link_only_packages})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY urdf/ DESTINATION ${CMAKE_INSTALL_DATADIR}/screwik/urdf FILES_MATCHING PATTERN "*.urdf")

# For the tests (tests/models).
set(SCREWIK_URDF_BUILT ${urdf_built} PARENT_SCOPE)
