#include "sim/control/controller.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace t2m::sim {

ControlContext ControlContextFor(const EnvParams& env, double rate) {
  if (rate < 0 || std::isnan(rate))
    throw std::invalid_argument("control rate " + std::to_string(rate) +
                                " Hz must be > 0");
  ControlContext context;
  context.policy_dt = rate > 0 ? 1.0 / rate : env.PolicyDt();
  context.action_scale = env.control.action_scale;
  context.ema = env.control.ema;
  return context;
}

ControlFeedback SimulatedFeedback(const Scene& scene, const mjData* data) {
  ControlFeedback feedback;
  feedback.lid_angle_known = true;
  feedback.lid_angle = scene.LidAngle(data);
  return feedback;
}

}  // namespace t2m::sim
