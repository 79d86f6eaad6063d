# tac2motion::sim — everything MuJoCo: scene generation, env, tactile, rewards.
add_library(t2m_sim
  atomic_file.cc
  action_filter.cc
  batched_env.cc
  demo_recorder.cc
  env_config.cc
  env_params.cc
  evaluator.cc
  rotation_metrics.cc
  finger_ik.cc
  grasp_pose.cc
  hand_builder.cc
  lid_builder.cc
  lid_env.cc
  lid_profile.cc
  mujoco_handles.cc
  observation_layout.cc
  offscreen_renderer.cc
  reward.cc
  reward_terms.cc
  scene.cc
  scene_builder.cc
  scene_params.cc
  scripted_twist.cc
  shadow_hand_spec.cc
  tactile.cc
  tactile_encoder.cc
  virtual_torque.cc
  thread_pool.cc
  xml_element.cc
)
add_library(tac2motion::sim ALIAS t2m_sim)
target_include_directories(t2m_sim PUBLIC ${PROJECT_SOURCE_DIR})
find_package(OpenGL REQUIRED COMPONENTS EGL)
target_link_libraries(t2m_sim PUBLIC tac2motion::model mujoco::mujoco spdlog::spdlog yaml-cpp Threads::Threads PRIVATE OpenGL::EGL)
