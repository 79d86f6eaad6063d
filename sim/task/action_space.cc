#include "sim/task/action_space.h"

#include <string>

namespace t2m::sim {
namespace {

bool IsCoupledJ1(const std::string& name) {
  return IsCoupledJoint(name) && name.back() == '1';
}

}  // namespace

ActionSpace::ActionSpace(HandActuation actuation) : actuation_(actuation) {
  const bool coupled = actuation == HandActuation::kCoupled;
  for (int j = 0; j < kNumHandJoints; ++j) {
    const std::string name = kHandJoints[j].name;
    if (coupled && IsCoupledJ1(name)) continue;  // driven through J2's slot
    joint_.push_back(j);
    // In kHandJoints order a finger's J1 follows its J2.
    partner_.push_back(coupled && IsCoupledJoint(name) ? j + 1 : -1);
  }
}

}  // namespace t2m::sim
