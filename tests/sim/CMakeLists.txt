t2m_add_test(sim_scene_test
  scene_params_test.cc
  scene_test.cc
  lid_profile_test.cc
  reachability_test.cc
  LIBS tac2motion::sim)
t2m_add_test(sim_env_test
  reward_tactile_test.cc
  rotation_metrics_test.cc
  thread_pool_test.cc
  env_test.cc
  LIBS tac2motion::sim)
target_compile_definitions(sim_env_test PRIVATE T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
t2m_add_test(sim_render_test render_test.cc LIBS tac2motion::sim)
# The render command end to end: a short scripted rollout encoded by ffmpeg.
add_test(NAME render_command
  COMMAND $<TARGET_FILE:tac2motion> render --controller scripted --steps 30
          --width 160 --height 120 --out ${CMAKE_CURRENT_BINARY_DIR}/render_test.mp4)
