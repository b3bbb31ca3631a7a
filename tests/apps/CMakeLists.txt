# The `screwik` command, run as a process (popen) and checked against the library's own answers.
if(NOT TARGET screwik)
  message(STATUS "SCREWIK_BUILD_APPS is OFF: tests/apps skipped")
  return()
endif()
screwik_add_test(screwik_command_test
  SOURCES screwik_process.cpp fk_command_test.cpp backends_command_test.cpp
          solve_command_test.cpp compare_command_test.cpp bad_input_test.cpp
          selection_command_test.cpp goal_command_test.cpp options_command_test.cpp
          info_command_test.cpp
  LIBS screwik::backends nlohmann_json::nlohmann_json)
target_compile_definitions(screwik_command_test PRIVATE SCREWIK_EXECUTABLE="$<TARGET_FILE:screwik>")
add_dependencies(screwik_command_test screwik)
screwik_add_test(screwik_paper_apps_test
  SOURCES screwik_process.cpp trajectory_command_test.cpp paper_command_test.cpp
  LIBS screwik::backends screwik::models)
target_compile_definitions(screwik_paper_apps_test PRIVATE SCREWIK_EXECUTABLE="$<TARGET_FILE:screwik>")
add_dependencies(screwik_paper_apps_test screwik)
