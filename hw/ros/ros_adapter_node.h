// `tac2motion ros-adapter`: joins the DDS bridge as the hand and talks ROS 1
// to Shadow's driver, so `deploy` runs unchanged against the real hand. DDS
// side as hwsim (joint_command and estop in, joint_state and hand_status
// out, the same HandSafety); ROS side: /joint_states in, the coupled J0
// targets out as a one-point trajectory_msgs/JointTrajectory on
// /<ros.controller>/command every hand tick. Built only with roscpp.
#ifndef T2M_HW_ROS_ROS_ADAPTER_NODE_H_
#define T2M_HW_ROS_ROS_ADAPTER_NODE_H_

#include <atomic>
#include <cstdint>
#include <string>

#include "hw/bridge_config.h"
#include "hw/hand_safety.h"
#include "hw/loop_timer.h"

namespace t2m::hw {

struct RosAdapterOptions {
  double duration = 0;        // s, 0 = until stopped
  double driver_timeout = 5;  // s to wait for the ROS master and the driver
};

struct RosAdapterSummary {
  LoopStats loop;
  SafetyCounters counters;
  HandMode final_mode = HandMode::kIdle;
  int64_t driver_states = 0;      // /joint_states messages received
  int64_t bad_driver_states = 0;  // of them unreadable (logged, not used)
  int64_t trajectories_sent = 0;
  int driver_silences = 0;  // times /joint_states stopped → fault, hold
  // s since the driver measured the state in use, per tick (its stamp)
  double driver_age_p50 = 0, driver_age_p99 = 0;
  // ros.tactile_topic: PST messages forwarded as tactile pressure, and
  // those of the wrong size (logged, not used).
  int64_t pressure_states = 0, bad_pressure_states = 0;
  std::string Describe() const;
};

RosAdapterSummary RunRosAdapter(const BridgeConfig& config,
                                const RosAdapterOptions& options,
                                const std::atomic<bool>& stop);

}  // namespace t2m::hw

#endif  // T2M_HW_ROS_ROS_ADAPTER_NODE_H_
