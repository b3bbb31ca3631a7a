# Fuzz targets, one per parser of user input (LLVMFuzzerTestOneInput each), and their seed corpora
# in corpus/<target>/ (the regression inputs of past findings among them). Other tools read this
# folder by name.
#  - In the suite (SCREWIK_BUILD_TESTS), each target runs once on every file of its corpus
#    (fuzz_corpus_<target>), with any compiler.
#  - With SCREWIK_BUILD_FUZZERS (clang, flags from scripts/fuzz.sh), fuzz_<target> is a libFuzzer
#    executable.
find_package(CLI11 2 CONFIG REQUIRED)
set(app_dir ${PROJECT_SOURCE_DIR}/apps/screwik)

set(model_json_sources model_json_fuzzer.cpp)
set(model_json_libraries screwik::models)
set(target_file_sources target_file_fuzzer.cpp)
set(target_file_libraries screwik::models)
set(urdf_sources urdf_fuzzer.cpp)
set(urdf_libraries screwik::models)
# The command's parsers live in the app: their sources are compiled in.
set(cli_parsers_sources cli_parsers_fuzzer.cpp ${app_dir}/number_list.cpp
  ${app_dir}/target_pose.cpp ${app_dir}/solver_flags.cpp ${app_dir}/log_goal_flags.cpp)
set(cli_parsers_libraries screwik::backends screwik::models CLI11::CLI11)
set(trajectory_csv_sources trajectory_csv_fuzzer.cpp ${app_dir}/pose_path.cpp
  ${app_dir}/target_pose.cpp)
set(trajectory_csv_libraries screwik::models)

foreach(target model_json target_file urdf cli_parsers trajectory_csv)
  set(executables "")
  if(SCREWIK_BUILD_TESTS)
    add_executable(fuzz_replay_${target} ${${target}_sources} corpus_replay_main.cpp)
    add_test(NAME fuzz_corpus_${target}
      COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    list(APPEND executables fuzz_replay_${target})
  endif()
  if(SCREWIK_BUILD_FUZZERS)
    add_executable(fuzz_${target} ${${target}_sources})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    list(APPEND executables fuzz_${target})
  endif()
  foreach(executable IN LISTS executables)
    target_include_directories(${executable} PRIVATE ${app_dir})
    target_link_libraries(${executable} PRIVATE ${${target}_libraries})
  endforeach()
endforeach()
