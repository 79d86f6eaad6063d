#include "sim/task/policy_interface.h"

#include <cstdio>

namespace t2m::sim {
namespace {

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.10g", value);
  return buffer;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> PolicyInterface(
    const EnvParams& env) {
  return {
      {"control.action_clip", Number(env.control.action_clip)},
      {"control.action_scale", Number(env.control.action_scale)},
      {"control.ema", Number(env.control.ema)},
      {"control.joint_ema", Number(env.control.joint_ema)},
      {"control.policy_rate", Number(1.0 / env.PolicyDt())},
      {"control.substeps", std::to_string(env.control.substeps)},
      {"lid.num_guides", std::to_string(env.scene.lid.num_guides)},
      {"scene.taxels_per_finger", std::to_string(env.scene.taxels_per_finger)},
      {"scene.timestep", Number(env.scene.timestep)},
      {"tactile.encoder", env.tactile.encoder},
      {"tactile.epsilon", Number(env.tactile.epsilon)},
      {"tactile.observation",
       env.tactile.observation == TactileObservation::kContact ? "contact"
                                                               : "distance"},
  };
}

std::string FirstInterfaceDifference(const EnvParams& trained,
                                     const EnvParams& now) {
  const auto a = PolicyInterface(trained), b = PolicyInterface(now);
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].second != b[i].second)
      return a[i].first + ": " + a[i].second + " in training, " + b[i].second +
             " now";
  return "";
}

}  // namespace t2m::sim
