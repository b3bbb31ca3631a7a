# The Python package `screwik` (pybind11): <build>/python/screwik/ holds __init__.py and the
# compiled _screwik module, so that PYTHONPATH=<build>/python imports it from the build tree;
# `cmake --install` puts the same folder under <prefix>/${SCREWIK_PYTHON_INSTALL_DIR}.
# lib/python3.X/dist-packages: Debian's python3.X looks there under /usr and /usr/local (and
# under /usr also in lib/python3/dist-packages, but not under /usr/local).
set(SCREWIK_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages CACHE STRING
    "Where cmake --install puts the Python package, relative to the prefix")

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/screwik)
pybind11_add_module(screwik_python MODULE
  src/module.cpp
  src/conversions.cpp
  src/robot_bindings.cpp
  src/goal_bindings.cpp
  src/solver_bindings.cpp
  src/interrupt.cpp)
target_link_libraries(screwik_python PRIVATE screwik::backends screwik::models)
target_compile_options(screwik_python PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
set_target_properties(screwik_python PROPERTIES
  OUTPUT_NAME _screwik
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
set(package_sources screwik/__init__.py screwik/reachability.py)
foreach(source IN LISTS package_sources)
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${package_dir}/${name} COPYONLY)
endforeach()

# A shared build: the module finds the installed libraries from where it is installed.
if(BUILD_SHARED_LIBS)
  file(RELATIVE_PATH module_to_libdir
       ${CMAKE_INSTALL_PREFIX}/${SCREWIK_PYTHON_INSTALL_DIR}/screwik
       ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(screwik_python PROPERTIES INSTALL_RPATH "$ORIGIN/${module_to_libdir}")
endif()
install(TARGETS screwik_python LIBRARY DESTINATION ${SCREWIK_PYTHON_INSTALL_DIR}/screwik)
install(FILES ${package_sources} DESTINATION ${SCREWIK_PYTHON_INSTALL_DIR}/screwik)

if(SCREWIK_BUILD_TESTS)
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set(environment PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} PYTHONDONTWRITEBYTECODE=1)
  if(TARGET screwik)  # the command, to compare FK with
    list(APPEND environment SCREWIK_CLI=$<TARGET_FILE:screwik>)
  endif()
  # Sanitized code runs several times more slowly: the tests' hang guards (conftest.TIME_SCALE)
  # and this one grow with it.
  set(python_test_timeout 600)
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    list(APPEND environment SCREWIK_TEST_TIME_SCALE=10)
    set(python_test_timeout 3000)
  endif()
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${environment}" LABELS python
    TIMEOUT ${python_test_timeout})
endif()
