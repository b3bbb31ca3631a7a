# Core's tests, one executable per concept. The allocation test is its own executable because it
# replaces the global allocation functions. (tests/core/solver/ is added by tests/CMakeLists.txt.)
foreach(concept lie_group robot kinematic_tree joint_configuration product_of_exponentials objective goal log_goal
        allocation verification random_targets trajectory comparison)
  screwik_add_test(core_${concept}_test SOURCES ${concept}_test.cpp LIBS screwik::core screwik::models)
endforeach()
target_link_libraries(core_allocation_test PRIVATE screwik_allocation_counter)
screwik_add_test(core_batch_test BUILTIN_BACKENDS SOURCES batch_test.cpp)
screwik_add_test(core_tracking_test BUILTIN_BACKENDS SOURCES tracking_test.cpp)
screwik_add_test(core_batch_allocation_test SOURCES batch_allocation_test.cpp
  LIBS screwik::native screwik_allocation_counter)
# Also in the TSan configuration (scripts/sanitizer-build.sh tsan): the pool the Python Solver uses.
screwik_add_test(core_workspace_pool_test SOURCES workspace_pool_test.cpp LIBS screwik::native)
