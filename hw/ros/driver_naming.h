// Joint naming between the bridge (rh_FFJ1 ..., as sim::kHandJoints) and
// Shadow's ROS 1 driver, whose prefix is configuration (rh_ for a right
// hand, lh_ for a left one). Free of ROS so it is tested everywhere.
#ifndef T2M_HW_ROS_DRIVER_NAMING_H_
#define T2M_HW_ROS_DRIVER_NAMING_H_

#include <array>
#include <string>
#include <vector>

#include "sim/scene/shadow_hand_spec.h"

namespace t2m::hw::ros_bridge {

// "rh_FFJ1" → "<prefix>FFJ1".
std::string ToDriverName(const std::string& bridge_name,
                         const std::string& prefix);
// "<prefix>FFJ1" → "rh_FFJ1"; "" for a name without the prefix.
std::string FromDriverName(const std::string& driver_name,
                           const std::string& prefix);

// A driver joint state in the bridge's terms: finger joints in policy order
// and the wrist (rh_WRJ1, rh_WRJ2; 0 when absent). The driver reports J1
// and J2 separately; a J0 it may add as well is ignored. Velocities and
// efforts may be empty (sensor_msgs allows it): zeros then. Returns false
// and says why in `error` when a finger joint is missing or sizes differ.
struct DriverJoints {
  sim::JointValues position{}, velocity{}, effort{};
  std::array<double, 2> wrist_position{};
};
bool ReadDriverJoints(const std::vector<std::string>& names,
                      const std::vector<double>& position,
                      const std::vector<double>& velocity,
                      const std::vector<double>& effort,
                      const std::string& prefix, DriverJoints* out,
                      std::string* error);

}  // namespace t2m::hw::ros_bridge

#endif  // T2M_HW_ROS_DRIVER_NAMING_H_
