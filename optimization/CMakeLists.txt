# tac2motion::optimization — grasp IK (Ceres), the finger-gaiting NLP (Ipopt),
# derivative-free gait tuning (NLopt) and the gait-tracking controller.
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(t2m_optimization
  gait_check.cc
  gait_controller.cc
  gait_nlp.cc
  gait_params.cc
  gait_problem.cc
  gait_schedule.cc
  gait_constraint.cc
  contact_constraints.cc
  rate_constraints.cc
  gait_tuner.cc
  grasp_ik.cc
  rim_geometry.cc
  trajectory_io.cc
)
add_library(tac2motion::optimization ALIAS t2m_optimization)
target_include_directories(t2m_optimization PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(t2m_optimization
  PUBLIC tac2motion::sim
  PRIVATE Ceres::ceres NLopt::nlopt PkgConfig::IPOPT)
