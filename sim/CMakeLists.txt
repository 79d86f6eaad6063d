# tac2motion::sim — everything MuJoCo: scene generation, env, tactile, rewards.
add_library(t2m_sim
  finger_ik.cc
  grasp_pose.cc
  hand_builder.cc
  atomic_file.cc
  lid_builder.cc
  lid_profile.cc
  mujoco_handles.cc
  scene.cc
  scene_builder.cc
  scene_params.cc
  shadow_hand_spec.cc
  xml_element.cc
)
add_library(tac2motion::sim ALIAS t2m_sim)
target_include_directories(t2m_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(t2m_sim PUBLIC mujoco::mujoco spdlog::spdlog Threads::Threads)
