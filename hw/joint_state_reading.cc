#include "hw/joint_state_reading.h"

#include <spdlog/spdlog.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "hw/joint_map.h"

namespace t2m::hw {

void ReadJointState(const msg::JointState& s, sim::JointValues* q,
                    sim::JointValues* qd) {
  std::string error;
  const std::vector<std::string> names = Names(s.name());
  if (!NamedToPolicyOrder(names, s.position(), true, q, &error) ||
      !NamedToPolicyOrder(names, s.velocity(), true, qd, &error))
    throw std::runtime_error("deploy: bad joint state from the hand: " + error);
}

sim::JointValues StartTargets(const msg::JointState& s,
                              const sim::JointValues& measured) {
  sim::JointValues set_points{};
  std::string error;
  if (NamedToPolicyOrder(Names(s.name()), s.target(), true, &set_points,
                         &error))
    return set_points;
  spdlog::info(
      "deploy: the hand sends no set points ({}); targets start at "
      "its measured positions",
      error);
  return measured;
}

}  // namespace t2m::hw
