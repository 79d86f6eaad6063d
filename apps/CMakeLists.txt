# The controllers commands run by name (the registry) and the --policy /
# --controller choice: a library of its own so that its factory test can
# link it without the program.
# A new controller family's factory file is picked up without editing this.
file(GLOB T2M_CONTROLLER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/controllers/*.cc)
add_library(t2m_apps_controllers
  controller_choice.cc
  ${T2M_CONTROLLER_SOURCES}
)
target_include_directories(t2m_apps_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(t2m_apps_controllers PUBLIC tac2motion::sim
  tac2motion::rl tac2motion::optimization CLI11::CLI11)

# The run report (HTML page of a run folder): a library for its test.
add_library(t2m_apps_report
  report/run_report.cc
  report/svg_chart.cc
)
target_include_directories(t2m_apps_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(t2m_apps_report PUBLIC tac2motion::common)

# The run folder and the output rule every writing command obeys: a
# library for their test.
add_library(t2m_apps_files
  output_paths.cc
  run_folder.cc
)
target_include_directories(t2m_apps_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(t2m_apps_files PUBLIC tac2motion::common)

# The `tac2motion` command-line program: one file per command family, each
# parsing its options and calling the libraries.
add_executable(tac2motion
  bridge_options.cc
  cli_checks.h
  compare_command.cc
  method_spec.cc
  config_command.cc
  env_command.cc
  eval_command.cc
  gait_command.cc
  hw_commands.cc
  main.cc
  onnx_export.cc
  render_command.cc
  report_command.cc
  scene_command.cc
  stop_signal.cc
  tactile_command.cc
  train_command.cc
  policy_command.cc
  rank_launcher.cc
  ros_command.cc
  training_log.cc
  video_encoder.cc
)
target_link_libraries(tac2motion PRIVATE t2m_apps_controllers t2m_apps_report
  t2m_apps_files
  tac2motion::sim tac2motion::rl
  tac2motion::optimization tac2motion::hw CLI11::CLI11)
# Where `compare` finds benchmarks/paper_results.csv when run from elsewhere.
if(TARGET t2m_hw_ros)
  target_link_libraries(tac2motion PRIVATE t2m_hw_ros)
endif()
target_compile_definitions(tac2motion PRIVATE T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
