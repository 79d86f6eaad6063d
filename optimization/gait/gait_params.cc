#include "optimization/gait/gait_params.h"

#include <algorithm>

#include "common/param_check.h"

namespace t2m::optimization {
using common::Require;

void ValidateGaitParams(const GaitNlpParams& p) {
  Require(p.knots >= 4 && p.knots <= 400, "gait.knots", p.knots, "[4, 400]");
  Require(p.period > 0.05 && p.period < 60, "gait.period", p.period,
          "(0.05, 60) s");
  Require(p.squeeze > -0.009 && p.squeeze < 0.005, "gait.squeeze", p.squeeze,
          "(-0.009, 0.005) m");
  Require(p.height_fraction >= 0 && p.height_fraction <= 1,
          "gait.height_fraction", p.height_fraction, "[0, 1]");
  Require(p.swing_clearance > 0 && p.swing_clearance < 0.05,
          "gait.swing_clearance", p.swing_clearance, "(0, 0.05) m");
  Require(p.lift_time >= 0 && p.lift_time < p.period, "gait.lift_time",
          p.lift_time, "[0, period) s");
  Require(p.max_joint_velocity > 0, "gait.max_joint_velocity",
          p.max_joint_velocity, "> 0 rad/s");
  Require(p.max_lid_velocity > 0, "gait.max_lid_velocity", p.max_lid_velocity,
          "> 0 rad/s");
  Require(p.max_rotation > 0, "gait.max_rotation", p.max_rotation, "> 0 rad");
  Require(p.smoothness_weight >= 0 && p.effort_weight >= 0 &&
              p.rotation_weight >= 0,
          "gait weights",
          std::min({p.smoothness_weight, p.effort_weight, p.rotation_weight}),
          ">= 0");
  Require(p.initial_rotation >= 0 && p.initial_rotation <= p.max_rotation,
          "gait.initial_rotation", p.initial_rotation, "[0, max_rotation]");
}

double JointStepBound(const GaitNlpParams& p, int joint) {
  double velocity = p.max_joint_velocity;  // rad/s
  if (p.hand_velocity_limits)
    velocity = std::min(velocity, sim::kHandJoints[joint].max_velocity);
  return velocity * p.period / p.knots;
}

double RequiredClearance(const KnotSchedule& s, const GaitNlpParams& p, int k,
                         int f) {
  if (s.contact[k][f]) return p.squeeze;
  int nearest = s.knots;  // knots to the nearest hold, either way
  for (int d = 1; d < s.knots && nearest == s.knots; ++d)
    if (s.contact[(k + d) % s.knots][f] ||
        s.contact[(k - d + s.knots) % s.knots][f])
      nearest = d;
  const double t = nearest * p.period / p.knots;
  const double ramp = std::min(1.0, t / p.lift_time);
  return p.squeeze + ramp * (p.swing_clearance - p.squeeze);
}

}  // namespace t2m::optimization
