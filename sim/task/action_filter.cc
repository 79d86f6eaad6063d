#include "sim/task/action_filter.h"

#include <algorithm>
#include <cmath>

namespace t2m::sim {

void ActionFilter::Reset(const JointValues& start) {
  target_ = start;
  smoothed_.fill(0);
  clipped_.fill(0);
}

const JointValues& ActionFilter::Apply(const double* action,
                                       const double* noise) {
  const ControlParams& c = control_;
  for (int i = 0; i < kNumHandJoints; ++i) {
    double a = std::isfinite(action[i]) ? action[i] : 0.0;
    a = std::clamp(a, -c.action_clip, c.action_clip);
    clipped_[i] = a;
    if (noise) a = std::clamp(a + noise[i], -c.action_clip, c.action_clip);
    smoothed_[i] = c.ema * a + (1 - c.ema) * smoothed_[i];
    const auto& spec = kHandJoints[i];
    target_[i] = std::clamp(target_[i] + c.action_scale * smoothed_[i],
                            spec.lower, spec.upper);
  }
  return target_;
}

}  // namespace t2m::sim
