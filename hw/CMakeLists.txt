# tac2motion::hw — the DDS bridge: message types generated from idl/ by
# fastddsgen at build time, safety logic, the simulated-hand and deploy nodes.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(T2M_IDL ${CMAKE_CURRENT_SOURCE_DIR}/idl/hand_msgs.idl)
set(T2M_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/hw/msg)
set(T2M_GEN_SOURCES
  ${T2M_GEN_DIR}/hand_msgs.cxx
  ${T2M_GEN_DIR}/hand_msgsPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${T2M_GEN_SOURCES} ${T2M_GEN_DIR}/hand_msgs.h ${T2M_GEN_DIR}/hand_msgsPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${T2M_GEN_DIR}
  COMMAND ${FASTDDSGEN} -replace -d ${T2M_GEN_DIR} ${T2M_IDL} > ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen.log
  DEPENDS ${T2M_IDL}
  COMMENT "fastddsgen: generating DDS types from hand_msgs.idl"
  VERBATIM)

# Generated code is eProsima's, not ours: build it without our warning flags.
add_library(t2m_hw_msgs ${T2M_GEN_SOURCES})
target_compile_options(t2m_hw_msgs PRIVATE -w)
target_include_directories(t2m_hw_msgs PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(t2m_hw_msgs PUBLIC fastrtps fastcdr)

add_library(t2m_hw
  bridge_config.cc
  bridge_fields.cc
  dds_participant.cc
  deploy_node.cc
  hand_contract.cc
  hand_endpoint.cc
  hand_safety.cc
  joint_map.cc
  joint_state_reading.cc
  loop_timer.cc
  qos.cc
  reality.cc
  ros/driver_naming.cc
  ros/master_uri.cc
  ros/pst_calibration.cc
  sim_hand_node.cc
)
add_library(tac2motion::hw ALIAS t2m_hw)
target_include_directories(t2m_hw PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(t2m_hw PUBLIC t2m_hw_msgs tac2motion::sim yaml-cpp)

# The ROS 1 adapter (ros/) builds only where Debian's roscpp is installed;
# Debian ships no roscppConfig.cmake, so it is found with pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ROS1 IMPORTED_TARGET GLOBAL roscpp sensor_msgs trajectory_msgs)
if(ROS1_FOUND)
  add_library(t2m_hw_ros ros/ros_adapter_node.cc)
  target_link_libraries(t2m_hw_ros PUBLIC t2m_hw PkgConfig::ROS1)
  target_compile_definitions(t2m_hw_ros PUBLIC T2M_HAVE_ROS=1)
else()
  message(STATUS "ROS 1 (roscpp) not found: `tac2motion ros-adapter` is not "
                 "built (scripts/install-deps.sh installs it)")
endif()
