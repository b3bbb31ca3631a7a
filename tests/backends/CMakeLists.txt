# The conformance suite over every backend this build has.
screwik_add_test(backends_conformance_test BUILTIN_BACKENDS SOURCES backend_conformance_test.cpp
  LIBS screwik_backend_conformance)
screwik_add_test(goal_defaults_test BUILTIN_BACKENDS SOURCES goal_defaults_test.cpp)
if(SCREWIK_URDF_BUILT)
  target_compile_definitions(goal_defaults_test PRIVATE
    SCREWIK_URDF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../models/urdf")
endif()
