#include "sim/task/policy_interface.h"

#include <algorithm>
#include <cmath>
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
      {"control.policy_rate", Number(env.PolicyRate())},
      {"control.substeps", std::to_string(env.control.substeps)},
      {"lid.num_guides", std::to_string(env.scene.lid.num_guides)},
      {"scene.taxels_per_finger", std::to_string(env.scene.taxels_per_finger)},
      {"scene.timestep", Number(env.scene.timestep)},
      {"tactile.encoder", env.tactile.encoder},
      {"tactile.epsilon", Number(env.tactile.epsilon)},
      {"tactile.observation", TactileObservationName(env.tactile.observation)},
      {"tactile.pressure_full_scale", Number(env.tactile.pressure.full_scale)},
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

void AdoptPolicyInterface(const EnvParams& trained, EnvParams& env) {
  // control.episode_seconds stays the env's: in seconds, it keeps its length.
  const ControlParams& c = trained.control;
  env.control.action_clip = c.action_clip;
  env.control.action_scale = c.action_scale;
  env.control.ema = c.ema;
  env.control.joint_ema = c.joint_ema;
  env.control.policy_rate = c.policy_rate;
  env.control.substeps = c.substeps;
  env.scene.lid.num_guides = trained.scene.lid.num_guides;
  env.scene.taxels_per_finger = trained.scene.taxels_per_finger;
  env.scene.timestep = trained.scene.timestep;
  env.tactile.encoder = trained.tactile.encoder;
  env.tactile.epsilon = trained.tactile.epsilon;
  env.tactile.observation = trained.tactile.observation;
}

}  // namespace t2m::sim
