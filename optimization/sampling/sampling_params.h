// The sampling MPC's settings (`--planner-set key=value`), declared once as
// config fields: their ranges, units and help come from the same table the
// reference in docs/config.md is generated from.
#ifndef T2M_OPTIMIZATION_SAMPLING_SAMPLING_PARAMS_H_
#define T2M_OPTIMIZATION_SAMPLING_SAMPLING_PARAMS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "common/config_fields.h"

namespace t2m::optimization {

// What the rollouts perturb: the Ipopt gait's actions (the plan is a
// residual on them) or the previous plan alone (pure predictive sampling).
enum class SamplingNominal { kGait, kPrevious };

// The defaults are the best of a sweep on the v1 task at 60 Hz within one
// core's real-time budget (docs/results/sampling_mpc.md).
struct SamplingParams {
  SamplingNominal nominal = SamplingNominal::kGait;
  // The nominal gait played this many times faster than the control rate
  // allows it (TimeScaleFor): joints that cannot keep up lag, the rollouts
  // correct them.
  double nominal_speed = 2;
  int rollouts = 10;  // candidates per iteration, the current plan included
  int horizon = 9;    // policy steps per rollout
  // Spline knots over the horizon, linearly interpolated between (0 or
  // >= horizon: one per step). Fewer knots: smoother motions, fewer dims.
  int knots = 4;
  int iterations = 2;      // 1: predictive sampling; > 1: CEM refits
  int elites = 3;          // CEM: the best candidates the mean and std refit to
  double noise_std = 1.0;  // action units, per step and joint
  double min_std = 0.05;   // CEM: the refit std's floor (action units)
  int threads = 1;         // rollout threads (1: on the caller's)
  // Physics steps per 1/60 s joint-loop tick in the planning model (0: the
  // env's, 2): 1 halves a rollout's cost at twice the timestep.
  int physics_substeps = 1;
  // Real time: ms a plan may take (0: 0.8 of the control period); a
  // rollout still running then is dropped and the plan is counted late.
  double budget_ms = 0;
  // Cost = −(rotation_weight·Δθ + reward_weight·Σ reward) over the horizon,
  // + termination_cost if a rollout loses the lid (the env's termination).
  double rotation_weight = 100;  // per rad
  // A terminal term: − velocity_weight · (the lid's speed at the horizon's
  // end), so that short rollouts value leaving the lid turning.
  double velocity_weight = 0;  // per rad/s
  double reward_weight = 0;    // per unit of the env's reward
  double termination_cost = 100;
  // Blend of the measured joint positions into the predicted ones
  // (1: the measurement; smaller filters joint noise such as v2's 0.4 rad).
  double joint_gain = 1;
  uint64_t seed = 1;
};

const common::ConfigFields<SamplingParams>& SamplingFields();

// Defaults, then each "key=value" of `settings` (`--planner-set`); throws
// std::invalid_argument naming the setting for an unknown key or a value
// out of its range.
SamplingParams ParseSamplingSettings(const std::vector<std::string>& settings);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_SAMPLING_SAMPLING_PARAMS_H_
