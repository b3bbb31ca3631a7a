# Run as `cmake -P`: install BUILD_DIR into a fresh prefix, then build against it and run
#  - consumer/ (find_package(screwik) with every component): it must list every backend of every
#    library in EXPECTED_LIBRARIES and solve;
#  - native_consumer/ (COMPONENTS native only), configured with Ceres, NLopt, KDL and urdfdom
#    made unfindable: it must make lm and lm+niccd by name and solve, run from its own install;
#  - the Python package, when built: imported from the prefix, it must solve.
# With LIBRARY_SOURCE (and LIBRARY_OPTIONS), BUILD_DIR is first configured from that source and
# built, e.g. as shared libraries; the installed libraries' RPATH is then checked too.
# CXX_FLAGS and CXX_FLAGS_BUILD_TYPE (optional) are the compiler flags of every build here, e.g.
# the sanitizers' (scripts/sanitizer-build.sh); PYTHON_PRELOAD (optional) the sanitizer runtime
# the Python step preloads into /usr/bin/python3.
foreach(var BUILD_DIR CONSUMER_SOURCE NATIVE_CONSUMER_SOURCE WORK_DIR GENERATOR BUILD_TYPE
            CXX_COMPILER EXPECTED_LIBRARIES)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "consumer_test.cmake needs -D${var}=...")
  endif()
endforeach()

# The backends each library registers (issues 3 and 4).
set(backends_of_native nr ccd iccd niccd lm)
set(backends_of_ceres ceres-lm ceres-dogleg)
set(backends_of_nlopt nlopt-lbfgs nlopt-slsqp nlopt-tnewton)
set(backends_of_kdl kdl-nr-jl kdl-lma)

function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

function(expect_line text)
  string(FIND "${output}" "${text}\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected the line '${text}' in the output:\n${output}")
  endif()
endfunction()

string(TOUPPER ${BUILD_TYPE} build_type_upper)
set(compiler_options -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
if(DEFINED CXX_FLAGS)
  list(APPEND compiler_options "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
endif()
if(DEFINED CXX_FLAGS_BUILD_TYPE)
  list(APPEND compiler_options "-DCMAKE_CXX_FLAGS_${build_type_upper}=${CXX_FLAGS_BUILD_TYPE}")
endif()

file(REMOVE_RECURSE ${WORK_DIR})
if(DEFINED LIBRARY_SOURCE)
  run("library configure" ${CMAKE_COMMAND} -S ${LIBRARY_SOURCE} -B ${BUILD_DIR} -G ${GENERATOR}
      -DCMAKE_BUILD_TYPE=${BUILD_TYPE} ${compiler_options} ${LIBRARY_OPTIONS})
  run("library build" ${CMAKE_COMMAND} --build ${BUILD_DIR})
endif()
set(prefix ${WORK_DIR}/prefix)
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
set(consumer_options -G ${GENERATOR} -DCMAKE_BUILD_TYPE=${BUILD_TYPE} ${compiler_options}
    -DCMAKE_PREFIX_PATH=${prefix})
# The installed programs must find the libraries by RPATH alone.
set(run_env ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH)

# The native solvers alone, on a machine without the other backends' libraries.
set(native_build ${WORK_DIR}/native_build)
run("native-only consumer configure" ${CMAKE_COMMAND} -S ${NATIVE_CONSUMER_SOURCE}
    -B ${native_build} ${consumer_options} -DCMAKE_INSTALL_PREFIX=${WORK_DIR}/consumer_prefix
    -DCMAKE_DISABLE_FIND_PACKAGE_Ceres=ON -DCMAKE_DISABLE_FIND_PACKAGE_NLopt=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_orocos_kdl=ON -DCMAKE_DISABLE_FIND_PACKAGE_urdfdom=ON)
run("native-only consumer build" ${CMAKE_COMMAND} --build ${native_build})
run("native-only consumer install" ${CMAKE_COMMAND} --install ${native_build})
run("native-only consumer run" ${run_env} ${WORK_DIR}/consumer_prefix/bin/screwik_lm_consumer)
message(STATUS "native-only consumer output:\n${output}")
expect_line("lm: converged")
expect_line("lm+niccd: converged")

# Every component.
run("consumer configure" ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${WORK_DIR}/build
    ${consumer_options})
run("consumer build" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run("consumer run" ${run_env} ${WORK_DIR}/build/screwik_consumer)
message(STATUS "consumer output:\n${output}")
string(REPLACE ";" "," expected_text "${EXPECTED_LIBRARIES}")
expect_line("config backend libraries: ${expected_text}")
expect_line("built backend libraries: ${expected_text}")
foreach(library IN LISTS EXPECTED_LIBRARIES)
  if(NOT DEFINED backends_of_${library})
    message(FATAL_ERROR "consumer_test.cmake does not know the backends of library '${library}'")
  endif()
  foreach(backend IN LISTS backends_of_${library})
    expect_line("backend: ${backend}")
  endforeach()
endforeach()
expect_line("solve: converged")

# The Python package, when the build has it: /usr/bin/python3 imports it and its reachability
# module from the prefix and solves (a shared build's libraries found by the module's RPATH alone).
file(GLOB python_package ${prefix}/lib/python3*/dist-packages)
if(python_package AND EXISTS ${python_package}/screwik/__init__.py)
  # Lines, not ';' (a CMake list separator).
  set(python_code "import screwik\nimport screwik.reachability\nr = screwik.load_robot('ur5')\n\
print('python:', screwik.Solver(r).solve(r.fk([0.1] * 6)).status)")
  set(python_env ${run_env})
  if(PYTHON_PRELOAD)
    # Leak detection off: CPython frees its own objects lazily at exit.
    list(APPEND python_env LD_PRELOAD=${PYTHON_PRELOAD} ASAN_OPTIONS=detect_leaks=0)
  endif()
  run("python import" ${python_env} PYTHONPATH=${python_package} /usr/bin/python3 -c
      "${python_code}")
  message(STATUS "python output:\n${output}")
  expect_line("python: converged")
endif()

# Shared libraries: each installed one that needs another finds it beside itself ($ORIGIN), so a
# consumer linked with only some of them (or with --as-needed) still loads.
file(GLOB shared_libraries ${prefix}/lib*/libscrewik_*.so)
foreach(library IN LISTS shared_libraries)
  run("readelf ${library}" readelf -d ${library})
  string(FIND "${output}" "libscrewik_core.so" needs_core)
  string(FIND "${output}" "[$ORIGIN]" has_origin)
  if(NOT needs_core EQUAL -1 AND has_origin EQUAL -1)
    message(FATAL_ERROR "${library} needs libscrewik_core.so but has no RUNPATH $ORIGIN:\n${output}")
  endif()
endforeach()
