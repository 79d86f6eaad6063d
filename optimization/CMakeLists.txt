# tac2motion::optimization — grasp IK (Ceres), the finger-gaiting NLP (Ipopt),
# derivative-free gait tuning (NLopt) and the gait-tracking controller.
# Debian's Ceres target (and FindBLAS, via its SuiteSparse lookup) name
# ATLAS's libf77blas and libatlas explicitly; linked ahead of libtorch they
# took libtorch's sgemm_, and the PPO update ran 2x slower than on OpenBLAS
# (README, training throughput). Ceres needs only the BLAS/LAPACK interface:
# libblas.so.3/liblapack.so.3, the alternatives install-deps points at
# OpenBLAS.
set(BLA_VENDOR Generic)
find_package(Ceres REQUIRED)
foreach(_target Ceres::ceres SuiteSparse::CHOLMOD SuiteSparse::SPQR
                CXSparse::CXSparse)
  if(TARGET ${_target})
    get_target_property(_libs ${_target} INTERFACE_LINK_LIBRARIES)
    if(_libs)
      list(FILTER _libs EXCLUDE REGEX "libf77blas|libatlas")
      set_target_properties(${_target} PROPERTIES INTERFACE_LINK_LIBRARIES
                                                  "${_libs}")
    endif()
  endif()
endforeach()
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(t2m_optimization
  gait/gait_check.cc
  tracking/gait_controller.cc
  gait/gait_ipopt.cc
  gait/gait_nlp.cc
  receding/horizon_shift.cc
  gait/ipopt_status.cc
  gait/solve_status.cc
  gait/gait_params.cc
  gait/gait_problem.cc
  gait/gait_problem_hessian.cc
  gait/gait_schedule.cc
  gait/gait_layout.cc
  gait/contact_constraints.cc
  gait/rate_constraints.cc
  tuning/gait_tuner.cc
  grasp/grasp_ik.cc
  gait/hold_locator.cc
  gait/knot_kinematics.cc
  mpc/lid_angle_estimator.cc
  mpc/mpc_controller.cc
  mpc/plan_worker.cc
  receding/receding_mpc_controller.cc
  receding/receding_params.cc
  receding/receding_solver.cc
  gait/rim_geometry.cc
  sampling/sampling_controller.cc
  sampling/sampling_params.cc
  sampling/sampling_planner.cc
  gait/trajectory_io.cc
)
add_library(tac2motion::optimization ALIAS t2m_optimization)
target_include_directories(t2m_optimization PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(t2m_optimization
  PUBLIC tac2motion::sim
  PRIVATE Ceres::ceres NLopt::nlopt PkgConfig::IPOPT)
