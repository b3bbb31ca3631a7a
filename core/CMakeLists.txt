# Core: Lie groups, the robot model, PoE kinematics, the objective, the backend interface and
# registry. Knows nothing of any optimisation library.
add_library(screwik_core
  src/lie_group.cpp
  src/kinematic_tree.cpp
  src/robot.cpp
  src/workspace.cpp
  src/product_of_exponentials.cpp
  src/goal.cpp
  src/objective.cpp
  src/backend.cpp
  src/deadline.cpp
  src/option_check.cpp
  src/run_options.cpp
  src/registry.cpp
  src/configuration_sampler.cpp
  src/joint_configuration.cpp
  src/length_unit.cpp
  src/solver.cpp
  src/selection.cpp
  src/posture.cpp
  src/verification.cpp
  src/random_targets.cpp
  src/trajectory.cpp
  src/comparison.cpp
  src/batch.cpp
  src/workspace_pool.cpp)
add_library(screwik::core ALIAS screwik_core)
set_target_properties(screwik_core PROPERTIES EXPORT_NAME core OUTPUT_NAME screwik_core)
target_include_directories(screwik_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(screwik_core PUBLIC Eigen3::Eigen)
target_compile_features(screwik_core PUBLIC cxx_std_20)
target_compile_options(screwik_core PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

screwik_install_component(core TARGETS screwik_core PACKAGES "Eigen3 3.4 NO_MODULE")
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
