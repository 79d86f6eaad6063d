t2m_add_test(optimization_test
  grasp_ik_test.cc
  rim_geometry_test.cc
  gait_schedule_test.cc
  gait_problem_test.cc
  gait_nlp_test.cc
  mpc_test.cc
  receding_mpc_test.cc
  sampling_mpc_test.cc
  LIBS tac2motion::optimization)
target_compile_definitions(optimization_test PRIVATE T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
