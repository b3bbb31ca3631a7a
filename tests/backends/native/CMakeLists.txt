# The native backends. The component tests reach into backends/native/src (private headers).
foreach(concept joint_groups joint_decomposition coordinate_descent)
  screwik_add_test(native_${concept}_test SOURCES ${concept}_test.cpp LIBS screwik::native)
  target_include_directories(native_${concept}_test PRIVATE ${PROJECT_SOURCE_DIR}/backends/native/src)
endforeach()
foreach(concept native_backends levenberg_marquardt paper_simulations)
  screwik_add_test(native_${concept}_test BUILTIN_BACKENDS SOURCES ${concept}_test.cpp)
endforeach()
screwik_add_test(native_allocation_test SOURCES allocation_test.cpp LIBS screwik::native)
target_link_libraries(native_allocation_test PRIVATE screwik_allocation_counter)

# The core and the native solvers with assertions on (NDEBUG undefined), for the test above. A
# build whose flags already leave NDEBUG undefined (the sanitizer builds: -UNDEBUG) links the
# ordinary libraries; any other compiles them again into their own library, so that no
# assertion-free copy of an inline function is linked in.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set(build_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}")
string(REGEX MATCHALL "-[DU] *NDEBUG" ndebug_flags "${build_flags}")
list(POP_BACK ndebug_flags last_ndebug_flag)
if(last_ndebug_flag MATCHES "^-D")
  get_target_property(core_dir screwik_core SOURCE_DIR)
  get_target_property(core_sources screwik_core SOURCES)
  get_target_property(native_dir screwik_native SOURCE_DIR)
  get_target_property(native_sources screwik_native SOURCES)
  list(TRANSFORM core_sources PREPEND ${core_dir}/)
  list(TRANSFORM native_sources PREPEND ${native_dir}/)
  add_library(screwik_native_asserted STATIC ${core_sources} ${native_sources})
  target_include_directories(screwik_native_asserted
    PUBLIC ${core_dir}/include ${native_dir}/include PRIVATE ${native_dir}/src)
  target_link_libraries(screwik_native_asserted PUBLIC Eigen3::Eigen)
  target_compile_options(screwik_native_asserted PUBLIC -UNDEBUG)
  set(asserted_native screwik_native_asserted)
else()
  set(asserted_native screwik::native)
endif()
add_executable(native_assertions_test assertions_test.cpp)
target_link_libraries(native_assertions_test PRIVATE ${asserted_native} GTest::gtest
  GTest::gtest_main)
gtest_discover_tests(native_assertions_test DISCOVERY_TIMEOUT 60)

# One robot shared by two threads (also the test of the TSan configuration,
# scripts/sanitizer-build.sh tsan).
screwik_add_test(native_threads_test SOURCES threads_test.cpp LIBS screwik::native)
