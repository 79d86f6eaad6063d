#include "hw/ros/driver_naming.h"

#include "hw/joint_map.h"

namespace t2m::hw::ros_bridge {
namespace {
constexpr const char* kBridgePrefix = "rh_";
constexpr size_t kBridgePrefixSize = 3;
}  // namespace

std::string ToDriverName(const std::string& bridge_name,
                         const std::string& prefix) {
  if (bridge_name.rfind(kBridgePrefix, 0) != 0) return bridge_name;
  return prefix + bridge_name.substr(kBridgePrefixSize);
}

std::string FromDriverName(const std::string& driver_name,
                           const std::string& prefix) {
  if (driver_name.rfind(prefix, 0) != 0) return "";
  return kBridgePrefix + driver_name.substr(prefix.size());
}

bool ReadDriverJoints(const std::vector<std::string>& names,
                      const std::vector<double>& position,
                      const std::vector<double>& velocity,
                      const std::vector<double>& effort,
                      const std::string& prefix, DriverJoints* out,
                      std::string* error) {
  const size_t n = names.size();
  if (position.size() != n || (!velocity.empty() && velocity.size() != n) ||
      (!effort.empty() && effort.size() != n)) {
    *error = std::to_string(n) + " names but " +
             std::to_string(position.size()) + " positions, " +
             std::to_string(velocity.size()) + " velocities, " +
             std::to_string(effort.size()) + " efforts";
    return false;
  }
  // Finger joints only (J0 is the sum the controller uses, not a joint).
  std::vector<std::string> finger;
  std::vector<double> q, qd, tau;
  out->wrist_position = {0, 0};
  for (size_t i = 0; i < n; ++i) {
    const std::string name = FromDriverName(names[i], prefix);
    if (name == "rh_WRJ1" || name == "rh_WRJ2") {
      out->wrist_position[name == "rh_WRJ1" ? 0 : 1] = position[i];
      continue;
    }
    if (FingerJointIndex(name) < 0) continue;
    finger.push_back(name);
    q.push_back(position[i]);
    qd.push_back(velocity.empty() ? 0.0 : velocity[i]);
    tau.push_back(effort.empty() ? 0.0 : effort[i]);
  }
  return NamedToPolicyOrder(finger, q, false, &out->position, error) &&
         NamedToPolicyOrder(finger, qd, false, &out->velocity, error) &&
         NamedToPolicyOrder(finger, tau, false, &out->effort, error);
}

}  // namespace t2m::hw::ros_bridge
