t2m_add_test(hw_unit_test
  bridge_fields_test.cc
  clock_test.cc
  driver_naming_test.cc
  hand_contract_test.cc
  hand_safety_test.cc
  joint_map_test.cc
  joint_state_reading_test.cc
  master_uri_test.cc
  reality_test.cc
  LIBS tac2motion::hw)
target_include_directories(hw_unit_test PRIVATE ${PROJECT_SOURCE_DIR})
t2m_add_test(hw_bridge_test
  bridge_process_test.cc
  deploy_contract_test.cc
  bridge_security_test.cc
  sim2sim_trace_test.cc
  LIBS tac2motion::hw)
# The bridge tests start the real binary as separate processes.
add_dependencies(hw_bridge_test tac2motion)
target_compile_definitions(hw_bridge_test PRIVATE
  T2M_BINARY="$<TARGET_FILE:tac2motion>" T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(hw_bridge_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(hw_unit_test PRIVATE T2M_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The ROS 1 adapter against roscore and a roscpp fake of Shadow's driver;
# without ROS the test binary only reports why it is skipped.
t2m_add_test(hw_ros_test
  ros_adapter_test.cc
  LIBS tac2motion::hw)
add_dependencies(hw_ros_test tac2motion)
target_include_directories(hw_ros_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(hw_ros_test PRIVATE
  T2M_BINARY="$<TARGET_FILE:tac2motion>")
if(TARGET t2m_hw_ros)
  add_executable(fake_shadow_driver fake_shadow_driver.cc)
  target_link_libraries(fake_shadow_driver PRIVATE PkgConfig::ROS1)
  target_include_directories(fake_shadow_driver PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(hw_ros_test fake_shadow_driver)
  target_compile_definitions(hw_ros_test PRIVATE T2M_HAVE_ROS=1
    T2M_FAKE_DRIVER="$<TARGET_FILE:fake_shadow_driver>")
endif()
