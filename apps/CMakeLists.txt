add_executable(tac2motion
  main.cc
  env_command.cc
    compare_command.cc
    controller_choice.cc
  render_command.cc
  run_folder.cc
  output_paths.cc
  video_encoder.cc
  eval_command.cc
  hw_commands.cc
  stop_signal.cc
  gait_command.cc
  train_command.cc
  scene_command.cc
  tactile_command.cc
)
target_link_libraries(tac2motion PRIVATE tac2motion::sim tac2motion::rl tac2motion::optimization tac2motion::hw CLI11::CLI11)
