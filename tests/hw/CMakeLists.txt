t2m_add_test(hw_unit_test
  hand_safety_test.cc
  joint_map_test.cc
  LIBS tac2motion::hw)
t2m_add_test(hw_bridge_test
  bridge_process_test.cc
  LIBS tac2motion::hw)
# The bridge tests start the real binary as separate processes.
add_dependencies(hw_bridge_test tac2motion)
target_compile_definitions(hw_bridge_test PRIVATE
  T2M_BINARY="$<TARGET_FILE:tac2motion>" T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(hw_bridge_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(hw_unit_test PRIVATE T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
