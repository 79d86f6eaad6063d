add_executable(sim_benchmark sim_benchmark.cc)
target_link_libraries(sim_benchmark PRIVATE tac2motion::sim tac2motion::model benchmark::benchmark benchmark::benchmark_main)
add_executable(gait_benchmark gait_benchmark.cc)
target_link_libraries(gait_benchmark PRIVATE tac2motion::optimization benchmark::benchmark benchmark::benchmark_main)
# Lid clearance probe (README, "Why no method turns the square").
add_executable(lid_clearance lid_clearance.cc)
target_link_libraries(lid_clearance PRIVATE tac2motion::sim)
# Distributed PPO: the gradient all-reduce over Gloo (README, issue 17).
add_executable(allreduce_benchmark allreduce_benchmark.cc)
target_link_libraries(allreduce_benchmark PRIVATE tac2motion::rl benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(allreduce_benchmark PRIVATE T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The MPC's warm-started gait re-solves (README, issue 16).
add_executable(mpc_resolve mpc_resolve.cc)
target_link_libraries(mpc_resolve PRIVATE tac2motion::optimization)
add_executable(receding_resolve receding_resolve.cc)
target_link_libraries(receding_resolve PRIVATE tac2motion::optimization)
# The MuJoCo floor against the env on recorded states (issue 34).
add_executable(floor_benchmark floor_benchmark.cc)
target_link_libraries(floor_benchmark PRIVATE tac2motion::rl benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(floor_benchmark PRIVATE T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
