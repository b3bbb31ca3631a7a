# The JSON model format and built-in robots; URDF loading and the shipped URDFs (when built).
set(models_dir ${CMAKE_CURRENT_SOURCE_DIR}/../../models)

screwik_add_test(model_file_test SOURCES model_file_test.cpp LIBS screwik::models GTest::gmock)
target_compile_definitions(model_file_test PRIVATE SCREWIK_ROBOTS_DIR="${models_dir}/robots")
screwik_add_test(target_file_test SOURCES target_file_test.cpp LIBS screwik::models GTest::gmock)

if(SCREWIK_URDF_BUILT)
  screwik_add_test(urdf_test SOURCES urdf_test.cpp LIBS screwik::models GTest::gmock)
  target_compile_definitions(urdf_test PRIVATE SCREWIK_URDF_DIR="${models_dir}/urdf")
  screwik_add_test(model_tree_test SOURCES model_tree_test.cpp LIBS screwik::models GTest::gmock)
else()
  message(STATUS "URDF loading not built: tests/models/urdf_test skipped")
endif()
screwik_add_test(input_file_test SOURCES input_file_test.cpp LIBS screwik::models GTest::gmock)
screwik_add_test(output_file_test SOURCES output_file_test.cpp LIBS screwik::models GTest::gmock)
