# One test binary per sim/ room, linked to the room it tests (plus, for the
# scene test, the grasp poses it starts from).
t2m_add_test(sim_scene_test
  scene/lid_profile_test.cc
  scene/lid_shape_registry_test.cc
  scene/scene_params_test.cc
  scene/coupled_hand_test.cc
  scene/scene_test.cc
  LIBS t2m_sim_kinematics)
target_compile_definitions(sim_scene_test PRIVATE T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
t2m_add_test(sim_kinematics_test kinematics/reachability_test.cc
  LIBS t2m_sim_kinematics)
t2m_add_test(sim_sensing_test sensing/tactile_test.cc
  sensing/tactile_encoder_registry_test.cc LIBS t2m_sim_sensing)
t2m_add_test(sim_task_test
  task/action_pipeline_test.cc
  task/batched_env_test.cc
  task/coupled_action_test.cc
  task/env_config_test.cc
  task/env_fields_test.cc
  task/hand_plant_test.cc
  task/episode_dynamics_test.cc
  task/training_physics_test.cc
  task/joint_target_loop_test.cc
  task/lid_env_test.cc
  task/pressure_tactile_test.cc
  task/reward_test.cc
  task/task_version_test.cc
  task/virtual_torque_test.cc
  LIBS t2m_sim_control)
target_compile_definitions(sim_task_test PRIVATE T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(sim_task_test PRIVATE ${PROJECT_SOURCE_DIR})
t2m_add_test(sim_control_test control/scripted_twist_test.cc LIBS t2m_sim_control)
t2m_add_test(sim_eval_test eval/evaluator_test.cc eval/paper_results_test.cc
  eval/robustness_suite_test.cc
  eval/rotation_metrics_test.cc
  LIBS t2m_sim_eval)
target_compile_definitions(sim_eval_test PRIVATE T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
t2m_add_test(sim_render_test render/render_test.cc LIBS t2m_sim_render t2m_sim_scene)
# The render command end to end: a short scripted rollout encoded by ffmpeg.
add_test(NAME render_command
  COMMAND $<TARGET_FILE:tac2motion> render --controller scripted --steps 30
          --width 160 --height 120 --out ${CMAKE_CURRENT_BINARY_DIR}/render_test.mp4)
# Two controllers side by side on the same seed: a frame twice as wide.
add_test(NAME render_compare_command
  COMMAND $<TARGET_FILE:tac2motion> render --compare scripted zero --steps 10
          --width 80 --height 60 --out ${CMAKE_CURRENT_BINARY_DIR}/render_compare.mp4)
set_tests_properties(render_compare_command PROPERTIES
  PASS_REGULAR_EXPRESSION "frames \\(160x60, .*scripted: lid rotation .*zero: lid rotation")
