#include "sim/task/env_params.h"

#include "common/param_check.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/env_fields.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace t2m::sim {
using common::Require;
std::string RewardVariantName(RewardVariant v) {
  switch (v) {
    case RewardVariant::kTac2Motion:
      return "tac2motion";
    case RewardVariant::kCprRr:
      return "cpr_rr";
    case RewardVariant::kCrrRr:
      return "crr_rr";
    case RewardVariant::kBaseline:
      return "baseline";
  }
  return "unknown";
}

RewardVariant ParseRewardVariant(const std::string& name) {
  if (name == "tac2motion") return RewardVariant::kTac2Motion;
  if (name == "cpr_rr") return RewardVariant::kCprRr;
  if (name == "crr_rr") return RewardVariant::kCrrRr;
  if (name == "baseline") return RewardVariant::kBaseline;
  throw std::invalid_argument("reward.variant '" + name +
                              "' is unknown: expected tac2motion, cpr_rr, "
                              "crr_rr or baseline");
}

int EnvParams::TicksPerPolicyStep() const {
  if (control.policy_rate <= 0) return 1;
  const double tick = scene.timestep * control.substeps;  // s
  return std::max(
      1, static_cast<int>(std::lround(1.0 / (control.policy_rate * tick))));
}

int EnvParams::StepsIn(double seconds) const {
  const double steps = std::round(seconds / PolicyDt());
  if (!(steps < std::numeric_limits<int>::max()))
    return std::numeric_limits<int>::max();
  return std::max(1, static_cast<int>(steps));
}

bool RandomizationParams::DynamicsVary() const {
  for (const auto* r : {&actuator_kp, &joint_damping, &joint_friction,
                        &fingertip_friction, &lid_sliding_friction, &lid_mass})
    if ((*r)[0] != 1 || (*r)[1] != 1) return true;
  return lid_position > 0;
}

const char* TactileObservationName(TactileObservation observation) {
  switch (observation) {
    case TactileObservation::kDistance:
      return "distance";
    case TactileObservation::kContact:
      return "contact";
    case TactileObservation::kPressure:
      return "pressure";
  }
  return "?";
}

void EnvParams::Validate() const {
  scene.Validate();
  EnvFields().Validate(*this);  // every key's declared range
  // What relates two keys, or is not a number.
  const RandomizationParams& r = randomization;
  Require(r.lid_friction_min <= r.lid_friction_max,
          "randomization.lid_friction_min", r.lid_friction_min,
          "<= randomization.lid_friction_max");
  Require(r.lid_radius_min <= r.lid_radius_max, "randomization.lid_radius_min",
          r.lid_radius_min, "<= randomization.lid_radius_max");
  for (size_t i = 0; i < r.lid_shapes.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (r.lid_shapes[i] == r.lid_shapes[j])
        throw std::invalid_argument("randomization.lid_shapes names " +
                                    LidShapeName(r.lid_shapes[i]) + " twice");
  CheckTactileEncoderName(tactile.encoder);
  // The pressure encoder reads only the pressure sensors, and they feed
  // nothing else: one without the other is a config mistake.
  const bool pressure = tactile.observation == TactileObservation::kPressure;
  if (pressure != (tactile.encoder == "pressure"))
    throw std::invalid_argument(
        pressure ? "tactile.observation pressure needs tactile.encoder: "
                   "pressure (a taxel encoder cannot read pressure), not '" +
                       tactile.encoder + "'"
                 : std::string("tactile.encoder pressure needs "
                               "tactile.observation: pressure, not ") +
                       TactileObservationName(tactile.observation));
  // Below 1 Hz a tick count overflows long before anything useful runs.
  Require(control.policy_rate == 0 || control.policy_rate >= 1,
          "control.policy_rate", control.policy_rate,
          "0 (every joint-loop tick) or at least 1 Hz");
  if (control.policy_rate > 0) {
    // The policy acts on a tick: its period is a whole number of ticks.
    const double tick = scene.timestep * control.substeps;
    const double ticks = 1.0 / (control.policy_rate * tick);
    Require(std::abs(ticks - std::lround(ticks)) < 1e-6 && ticks >= 1,
            "control.policy_rate", control.policy_rate,
            "a divisor of the joint-loop rate 1/(scene.timestep × "
            "control.substeps)");
  }
  Require(termination_distance > tactile.epsilon, "termination_distance",
          termination_distance, "> tactile.epsilon");
}

}  // namespace t2m::sim
