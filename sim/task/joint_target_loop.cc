#include "sim/task/joint_target_loop.h"

#include <stdexcept>
#include <string>

namespace t2m::sim {

JointTargetLoop::JointTargetLoop(double ema) : ema_(ema) {
  if (!(ema > 0 && ema <= 1))
    throw std::invalid_argument("joint loop ema = " + std::to_string(ema) +
                                " is out of range: expected (0, 1]");
}

const JointValues& JointTargetLoop::Tick(const JointValues& target) {
  if (ema_ == 1) {
    command_ = target;  // exact: no rounding through the EMA
    return command_;
  }
  for (int j = 0; j < kNumHandJoints; ++j)
    command_[j] = ema_ * target[j] + (1 - ema_) * command_[j];
  return command_;
}

}  // namespace t2m::sim
