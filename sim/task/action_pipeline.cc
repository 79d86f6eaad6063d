#include "sim/task/action_pipeline.h"

#include <algorithm>

namespace t2m::sim {

ActionPipeline::ActionPipeline(const ControlParams& control,
                               const RandomizationParams& randomization)
    : randomization_(randomization), filter_(control) {}

void ActionPipeline::Reset(const JointValues& start) {
  filter_.Reset(start);
  have_previous_action_ = false;
}

const JointValues& ActionPipeline::Apply(
    const double* action, std::mt19937_64& rng,
    std::normal_distribution<double>& normal) {
  const RandomizationParams& dr = randomization_;
  auto uniform = [&rng] {
    return std::uniform_real_distribution<double>(0, 1)(rng);
  };
  if (dr.action_noise)
    for (double& n : noise_) n = dr.action_noise_std * normal(rng);
  // Action latency: this step applies the previous step's action.
  const bool late = dr.action_latency > 0 && uniform() < dr.action_latency &&
                    have_previous_action_;
  // A dropped action leaves the targets where they were.
  const bool dropped = dr.action_drop > 0 && uniform() < dr.action_drop;
  const double* noise = dr.action_noise ? noise_.data() : nullptr;
  const JointValues& target =
      dropped ? filter_.targets()
              : filter_.Apply(late ? previous_action_.data() : action, noise);
  if (dr.action_latency > 0) {
    std::copy(action, action + kNumHandJoints, previous_action_.begin());
    have_previous_action_ = true;
  }
  return target;
}

}  // namespace t2m::sim
