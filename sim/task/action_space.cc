#include "sim/task/action_space.h"

#include <stdexcept>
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

ActionSpace ActionSpace::ForDim(int dim) {
  if (dim == kNumHandJoints) return ActionSpace(HandActuation::kIndependent);
  if (dim == kNumCoupledActions) return ActionSpace(HandActuation::kCoupled);
  throw std::invalid_argument(
      "a policy with " + std::to_string(dim) + " actions: expected " +
      std::to_string(kNumHandJoints) + " (independent hand) or " +
      std::to_string(kNumCoupledActions) + " (coupled hand, J0 per finger)");
}

}  // namespace t2m::sim
