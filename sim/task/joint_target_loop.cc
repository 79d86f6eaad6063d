#include "sim/task/joint_target_loop.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace t2m::sim {

JointTargetLoop::JointTargetLoop(double ema) : ema_(ema) {
  if (!(ema > 0 && ema <= 1))
    throw std::invalid_argument("joint loop ema = " + std::to_string(ema) +
                                " is out of range: expected (0, 1]");
}

JointTargetLoop::JointTargetLoop(double ema, bool speed_limited,
                                 double tick_seconds)
    : JointTargetLoop(ema) {
  speed_limited_ = speed_limited;
  if (speed_limited && !(tick_seconds > 0))
    throw std::invalid_argument(
        "joint loop tick = " + std::to_string(tick_seconds) +
        " s: expected > 0 with the speed limits");
  for (int j = 0; j < kNumHandJoints; ++j)
    max_step_[j] = kHandJoints[j].max_velocity * tick_seconds;
}

const JointValues& JointTargetLoop::Tick(const JointValues& target) {
  if (!speed_limited_) {
    if (ema_ == 1) {
      command_ = target;  // exact: no rounding through the EMA
      return command_;
    }
    for (int j = 0; j < kNumHandJoints; ++j)
      command_[j] = ema_ * target[j] + (1 - ema_) * command_[j];
    return command_;
  }
  bool limited = false;
  for (int j = 0; j < kNumHandJoints; ++j) {
    const double wanted = ema_ * target[j] + (1 - ema_) * command_[j];
    const double step =
        std::clamp(wanted - command_[j], -max_step_[j], max_step_[j]);
    limited |= step != wanted - command_[j];
    command_[j] += step;
  }
  limited_ticks_ += limited ? 1 : 0;
  return command_;
}

}  // namespace t2m::sim
