t2m_add_test(rl_test
  blas_library_test.cc
  gae_test.cc
  running_stats_test.cc
  gaussian_test.cc
  point_mass_env.cc
  ppo_test.cc
  checkpoint_test.cc
  distributed_test.cc
  launch_settings_test.cc
  policy_file_test.cc
  overlap_test.cc
  ppo_loss_test.cc
  ppo_fields_test.cc
  tactile_autoencoder_test.cc
  warm_start_test.cc
  LIBS tac2motion::rl)
target_include_directories(rl_test PRIVATE ${PROJECT_SOURCE_DIR})
