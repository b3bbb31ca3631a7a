# One folder per backend; each depends on core and on one optimisation library, and exports its
# own target (screwik::native, screwik::ceres, screwik::nlopt, screwik::kdl) with an explicit
# registration function, and is a component of the installed package of the same name.
# screwik::backends (component "backends") links every one that was built and registers them all.
set(built native)
add_subdirectory(native)

# screwik_optional_backend(FOLDER PACKAGE OPTION): builds backends/FOLDER when OPTION is on and
# find_package(PACKAGE) succeeds, and records it for screwik::backends.
macro(screwik_optional_backend folder package option)
  if(${option})
    find_package(${package} QUIET)
    if(${package}_FOUND)
      add_subdirectory(${folder})
      list(APPEND built ${folder})
    else()
      message(WARNING "${package} not found: the ${folder} backend is not built "
                      "(${option}=OFF to silence)")
    endif()
  endif()
endmacro()
screwik_optional_backend(ceres Ceres SCREWIK_WITH_CERES)
screwik_optional_backend(nlopt NLopt SCREWIK_WITH_NLOPT)
screwik_optional_backend(kdl orocos_kdl SCREWIK_WITH_KDL)

add_library(screwik_backends builtin/builtin_backends.cpp)
add_library(screwik::backends ALIAS screwik_backends)
set_target_properties(screwik_backends PROPERTIES EXPORT_NAME backends OUTPUT_NAME screwik_backends)
target_include_directories(screwik_backends PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/builtin/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
foreach(backend IN LISTS built)
  string(TOUPPER ${backend} upper)
  target_link_libraries(screwik_backends PUBLIC screwik::${backend})
  target_compile_definitions(screwik_backends PRIVATE SCREWIK_HAVE_${upper}=1)
endforeach()
screwik_install_component(backends TARGETS screwik_backends REQUIRES ${built})
install(DIRECTORY builtin/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(SCREWIK_BUILT_BACKENDS ${built} PARENT_SCOPE)
