add_executable(tac2motion
  main.cc
  env_command.cc
  eval_command.cc
  gait_command.cc
  train_command.cc
  scene_command.cc
  tactile_command.cc
)
target_link_libraries(tac2motion PRIVATE tac2motion::sim tac2motion::rl tac2motion::optimization CLI11::CLI11)
