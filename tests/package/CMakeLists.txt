# The installed package: `cmake --install` into a temporary prefix, then consumer projects that
# only know find_package(screwik CONFIG): one with every component, which must see every backend
# library that this build has, registered through the static libraries (no static initialisers the
# linker could drop); one with COMPONENTS native alone, on a machine without the other backends'
# libraries (consumer_test.cmake).
if(CMAKE_BUILD_TYPE)
  set(consumer_build_type ${CMAKE_BUILD_TYPE})
else()
  set(consumer_build_type Release)
endif()
# The consumers are built with this build's compiler and flags (e.g. the sanitizers').
string(TOUPPER ${consumer_build_type} consumer_build_type_upper)
# An ASan build's Python module needs the sanitizer runtime in /usr/bin/python3, which is not
# instrumented: the Python step preloads it, as scripts/sanitizer-build.sh does for the pytest.
set(python_preload "")
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
    OUTPUT_VARIABLE python_preload OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
# A hang guard for the builds these tests make: a sanitized build compiles about twice as slowly
# (package_shared_libraries took more than 900 s in the first ASan run, on a loaded machine).
set(package_test_timeout 900)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(package_test_timeout 2400)
endif()
set(common_arguments
  -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
  -DNATIVE_CONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/native_consumer
  -DGENERATOR=${CMAKE_GENERATOR}
  -DBUILD_TYPE=${consumer_build_type}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
  "-DCXX_FLAGS_BUILD_TYPE=${CMAKE_CXX_FLAGS_${consumer_build_type_upper}}"
  "-DPYTHON_PRELOAD=${python_preload}")
add_test(NAME package_consumer_sees_every_built_backend
  COMMAND ${CMAKE_COMMAND} ${common_arguments}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test
    "-DEXPECTED_LIBRARIES=${SCREWIK_BUILT_BACKENDS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(package_consumer_sees_every_built_backend PROPERTIES
  TIMEOUT ${package_test_timeout})

# The same with screwik built as shared libraries: core, models and the native backends only,
# so that it stays quick (a separate build tree of this source, without apps and tests).
set(shared_options -DBUILD_SHARED_LIBS=ON -DSCREWIK_WITH_CERES=OFF -DSCREWIK_WITH_NLOPT=OFF
  -DSCREWIK_WITH_KDL=OFF -DSCREWIK_BUILD_APPS=OFF -DSCREWIK_BUILD_TESTS=OFF
  -DSCREWIK_BUILD_BENCHMARKS=OFF)
add_test(NAME package_shared_libraries
  COMMAND ${CMAKE_COMMAND} ${common_arguments}
    -DLIBRARY_SOURCE=${PROJECT_SOURCE_DIR}
    "-DLIBRARY_OPTIONS=${shared_options}"
    -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/shared_library_build
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/shared_package_test
    -DEXPECTED_LIBRARIES=native
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(package_shared_libraries PROPERTIES TIMEOUT ${package_test_timeout})
