# screwik_install_component(NAME TARGETS target… [REQUIRES component…] [PACKAGES "pkg args"…]
#                           [LINK_ONLY_PACKAGES "pkg args"…])
#
# Installs TARGETS as component NAME of the installed package, in their own export file
# (screwik-NAME-targets.cmake). screwikConfig.cmake includes it only when NAME is requested, or
# a requested component REQUIRES it, after finding its PACKAGES (each "name [version] [args]",
# as given to find_package): those its public interface uses, and, when a target is a static
# library, its LINK_ONLY_PACKAGES too (private link dependencies, which a static library hands on
# to its consumer's link; a shared library does not). Installed shared libraries find each other
# by RPATH $ORIGIN, so a consumer needs only the installed library directory.
function(screwik_install_component name)
  cmake_parse_arguments(C "" "" "TARGETS;REQUIRES;PACKAGES;LINK_ONLY_PACKAGES" ${ARGN})
  set(packages ${C_PACKAGES})
  foreach(target IN LISTS C_TARGETS)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "STATIC_LIBRARY")
      list(APPEND packages ${C_LINK_ONLY_PACKAGES})
    elseif(type STREQUAL "SHARED_LIBRARY")
      # No <target>_EXPORTS define (screwik exports no symbols by macro): the objects compile as
      # in a static build, so ccache serves one build's objects to the other.
      set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN" DEFINE_SYMBOL ""
        VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES packages)

  install(TARGETS ${C_TARGETS} EXPORT screwik-${name}-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT screwik-${name}-targets NAMESPACE screwik::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/screwik)
  set_property(GLOBAL APPEND PROPERTY SCREWIK_COMPONENTS ${name})
  set_property(GLOBAL PROPERTY SCREWIK_COMPONENT_${name}_REQUIRES ${C_REQUIRES})
  set_property(GLOBAL PROPERTY SCREWIK_COMPONENT_${name}_PACKAGES ${packages})
endfunction()

# screwik_component_table(OUT): the components in the order they were installed (each after
# those it requires), as the CMake code screwikConfig.cmake.in reads them from.
function(screwik_component_table out)
  get_property(components GLOBAL PROPERTY SCREWIK_COMPONENTS)
  set(text "set(_screwik_components ${components})\n")
  foreach(component IN LISTS components)
    get_property(requires GLOBAL PROPERTY SCREWIK_COMPONENT_${component}_REQUIRES)
    get_property(packages GLOBAL PROPERTY SCREWIK_COMPONENT_${component}_PACKAGES)
    string(APPEND text "set(_screwik_${component}_requires ${requires})\n")
    string(APPEND text "set(_screwik_${component}_packages")
    foreach(package IN LISTS packages)
      string(APPEND text " \"${package}\"")
    endforeach()
    string(APPEND text ")\n")
  endforeach()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()
