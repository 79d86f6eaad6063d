// The env's action interface as one reusable piece: a normalized action is
// clipped, optionally perturbed, EMA-smoothed, scaled to a joint-target
// increment and clamped to the joint limits. The env and the deploy node
// both use it, so a controller drives a real hand exactly as in training.
#ifndef T2M_SIM_TASK_ACTION_FILTER_H_
#define T2M_SIM_TASK_ACTION_FILTER_H_

#include <array>

#include "sim/scene/shadow_hand_spec.h"
#include "sim/task/env_params.h"

namespace t2m::sim {

class ActionFilter {
 public:
  explicit ActionFilter(const ControlParams& control) : control_(control) {}

  // New episode: targets start at `start`, the filter state at zero.
  void Reset(const JointValues& start);
  // One policy step. `noise` (may be null) is added after clipping, as the
  // env's action noise; non-finite actions count as 0.
  const JointValues& Apply(const double* action, const double* noise = nullptr);

  // Puts the filter where a controller that mirrors it knows it is (the
  // targets it observed, the ā it computed): for planning from a state.
  void Restore(const JointValues& target, const JointValues& smoothed) {
    target_ = target;
    smoothed_ = smoothed;
  }
  const JointValues& targets() const { return target_; }
  const JointValues& smoothed() const { return smoothed_; }
  const JointValues& clipped() const { return clipped_; }  // before noise

 private:
  ControlParams control_;
  JointValues target_{}, smoothed_{}, clipped_{};
};

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_ACTION_FILTER_H_
