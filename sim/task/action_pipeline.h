// The policy side of a step, as the env randomizes it: the action's noise
// (randomization.action_noise_std), its latency (the previous step's action
// applied, randomization.action_latency), its loss (the targets hold,
// randomization.action_drop), then the ActionFilter (clip, EMA, scale,
// joint limits). LidEnv runs it on every step; `deploy --training-noise`
// runs the same code on DDS, so that a simulated hand over DDS is the
// training env (hwsim adds the joint measurement noise, on the hand side).
// Draws come from the caller's stream, in a fixed order, so an env's
// episode is reproducible from its seed.
#ifndef T2M_SIM_TASK_ACTION_PIPELINE_H_
#define T2M_SIM_TASK_ACTION_PIPELINE_H_

#include <random>

#include "sim/scene/shadow_hand_spec.h"
#include "sim/task/action_filter.h"
#include "sim/task/env_params.h"

namespace t2m::sim {

class ActionPipeline {
 public:
  ActionPipeline(const ControlParams& control,
                 const RandomizationParams& randomization);

  // New episode: targets at `start`, no previous action.
  void Reset(const JointValues& start);
  // One policy step's joint targets from `action` (22 values). Draws, in
  // this order: 22 Gaussians (action noise), a uniform (latency), a
  // uniform (drop), each only when its setting is on.
  const JointValues& Apply(const double* action, std::mt19937_64& rng,
                           std::normal_distribution<double>& normal);

  ActionFilter& filter() { return filter_; }
  const ActionFilter& filter() const { return filter_; }
  const JointValues& targets() const { return filter_.targets(); }

 private:
  RandomizationParams randomization_;
  ActionFilter filter_;
  JointValues noise_{}, previous_action_{};
  bool have_previous_action_ = false;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_ACTION_PIPELINE_H_
