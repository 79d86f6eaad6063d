t2m_add_test(sim_scene_test
  scene_params_test.cc
  scene_test.cc
  lid_profile_test.cc
  reachability_test.cc
  LIBS tac2motion::sim)
