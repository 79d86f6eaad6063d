# tac2motion::sim — everything MuJoCo, in rooms (one CMake target each; a
# room may use only the rooms listed before it):
#   scene       the MJCF generator, the compiled scene and its index
#   kinematics  grasp poses and finger IK on the scene's model
#   sensing     taxels, guide distances, tactile encoders
#   task        the lid-twisting env: params, config, rewards, virtual torque,
#               and its batched form
#   control     the Controller interface and the scripted twist
#   eval        evaluation, the RS/RT/SR metrics, demonstration recording
#   render      offscreen EGL rendering
# One file per registered lid shape (sim/scene/lid_shape.h): a new shape's
# file is picked up without editing this list.
file(GLOB T2M_LID_SHAPE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/lid_shapes/*.cc)
add_library(t2m_sim_scene
  scene/hand_builder.cc
  scene/lid_builder.cc
  scene/lid_profile.cc
  scene/lid_shape.cc
  ${T2M_LID_SHAPE_SOURCES}
  scene/mujoco_handles.cc
  scene/scene.cc
  scene/scene_builder.cc
  scene/scene_fields.cc
  scene/scene_params.cc
  scene/shadow_hand_spec.cc
  scene/xml_element.cc
)
target_link_libraries(t2m_sim_scene PUBLIC tac2motion::common mujoco::mujoco spdlog::spdlog)

add_library(t2m_sim_kinematics
  kinematics/finger_ik.cc
  kinematics/grasp_pose.cc
  kinematics/grasp_residual.cc
)
target_link_libraries(t2m_sim_kinematics PUBLIC t2m_sim_scene)

add_library(t2m_sim_sensing
  sensing/fingertip_pressure.cc
  sensing/kinematic_tactile.cc
  sensing/tactile.cc
  sensing/tactile_encoder.cc
  sensing/tactile_encoder_registry.cc
)
target_link_libraries(t2m_sim_sensing PUBLIC t2m_sim_scene)

add_library(t2m_sim_task
  task/action_filter.cc
  task/action_space.cc
  task/actor_tactile.cc
  task/batched_env.cc
  task/env_assembly.cc
  task/env_config.cc
  task/env_fields.cc
  task/task_version.cc
  task/episode_dynamics.cc
  task/training_physics.cc
  task/joint_target_loop.cc
  task/env_params.cc
  task/lid_env.cc
  task/lid_env_state.cc
  task/lid_variants.cc
  task/observation_layout.cc
  task/policy_interface.cc
  task/reward.cc
  task/reward_terms.cc
  task/virtual_torque.cc
)
target_link_libraries(t2m_sim_task
  PUBLIC t2m_sim_sensing t2m_sim_kinematics tac2motion::model yaml-cpp)

add_library(t2m_sim_control
  control/controller.cc
  control/reference_controllers.cc
  control/scripted_twist.cc
)
target_link_libraries(t2m_sim_control PUBLIC t2m_sim_task)

add_library(t2m_sim_eval
  eval/demo_recorder.cc
  eval/eval_tables.cc
  eval/evaluator.cc
  eval/paper_results.cc
  eval/robustness_suite.cc
  eval/rotation_metrics.cc
)
target_link_libraries(t2m_sim_eval PUBLIC t2m_sim_control)

find_package(OpenGL REQUIRED COMPONENTS EGL)
add_library(t2m_sim_render
  render/offscreen_renderer.cc
)
target_link_libraries(t2m_sim_render
  PUBLIC tac2motion::common mujoco::mujoco PRIVATE OpenGL::EGL)

# Everything above, for the layers that use sim/ as a whole.
add_library(t2m_sim INTERFACE)
add_library(tac2motion::sim ALIAS t2m_sim)
target_link_libraries(t2m_sim INTERFACE
  t2m_sim_scene t2m_sim_kinematics t2m_sim_sensing t2m_sim_task
  t2m_sim_control t2m_sim_eval t2m_sim_render)
