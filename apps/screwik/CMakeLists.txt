add_executable(screwik
  main.cpp
  fk_command.cpp
  solve_command.cpp
  backends_command.cpp
  info_command.cpp
  compare_command.cpp
  robot_option.cpp
  number_list.cpp
  log_goal_flags.cpp
  posture_flags.cpp
  target_pose.cpp
  json_values.cpp
  solver_flags.cpp
  comparison.cpp
  comparison_report.cpp
  comparison_plot.cpp
  progress_bar.cpp
  machine_description.cpp
  pose_path.cpp
  letter_f_path.cpp
  trajectory_csv.cpp
  python_plot.cpp
  trajectory_command.cpp
  paper_tables.cpp
  paper_simulations.cpp
  paper_command.cpp)
target_link_libraries(screwik PRIVATE screwik::backends screwik::models CLI11::CLI11
  nlohmann_json::nlohmann_json)
# The plot script: beside the installed binary (../share/screwik) or, in a build tree, the source.
target_compile_definitions(screwik PRIVATE
  SCREWIK_PLOT_SCRIPT_SOURCE="${PROJECT_SOURCE_DIR}/apps/plots/plot_compare.py"
  SCREWIK_PLOT_SCRIPT_INSTALLED="${CMAKE_INSTALL_DATADIR}/screwik/plot_compare.py"
  SCREWIK_PLOTS_SOURCE_DIR="${PROJECT_SOURCE_DIR}/apps/plots"
  SCREWIK_PLOTS_INSTALLED_DIR="${CMAKE_INSTALL_DATADIR}/screwik"
  SCREWIK_BUILD_TYPE="$<CONFIG>")
target_compile_options(screwik PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
install(TARGETS screwik RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
