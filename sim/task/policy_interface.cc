#include "sim/task/policy_interface.h"

#include <cstdio>
#include <functional>

namespace t2m::sim {
namespace {

std::string Number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.10g", value);
  return buffer;
}

// One interface setting: its key, its value as text, and how a policy's
// value is copied into another env. The list below is the only place the
// keys are named, so the comparison and the copy cannot disagree.
struct InterfaceKey {
  const char* key;
  std::function<std::string(const EnvParams&)> show;
  std::function<void(const EnvParams& from, EnvParams& to)> copy;
};

// A key whose value is one field, compared as `format` shows it. `field`
// is a generic lambda (auto& p) -> auto&, so it reads a const env and
// writes a mutable one.
template <typename Field, typename Format>
InterfaceKey Key(const char* key, Field field, Format format) {
  return {key, [field, format](const EnvParams& p) { return format(field(p)); },
          [field](const EnvParams& from, EnvParams& to) {
            field(to) = field(from);
          }};
}

const std::vector<InterfaceKey>& InterfaceKeys() {
  const auto number = [](double v) { return Number(v); };
  const auto integer = [](int v) { return std::to_string(v); };
  const auto text = [](const std::string& v) { return v; };
  static const std::vector<InterfaceKey> kKeys = {
      Key(
          "control.action_clip",
          [](auto& p) -> auto& { return p.control.action_clip; }, number),
      Key(
          "control.action_scale",
          [](auto& p) -> auto& { return p.control.action_scale; }, number),
      Key(
          "control.ema", [](auto& p) -> auto& { return p.control.ema; },
          number),
      Key(
          "control.joint_ema",
          [](auto& p) -> auto& { return p.control.joint_ema; }, number),
      // The rate as the policy acts (1 / PolicyDt()); the config value (0 =
      // every tick) is what is copied.
      {"control.policy_rate",
       [](const EnvParams& p) { return Number(p.PolicyRate()); },
       [](const EnvParams& from, EnvParams& to) {
         to.control.policy_rate = from.control.policy_rate;
       }},
      Key(
          "control.substeps",
          [](auto& p) -> auto& { return p.control.substeps; }, integer),
      // The action's size and meaning (22 joints, or 18 with J0 coupled).
      {"hand.actuation",
       [](const EnvParams& p) {
         return std::string(HandActuationName(p.scene.hand.actuation));
       },
       [](const EnvParams& from, EnvParams& to) {
         to.scene.hand.actuation = from.scene.hand.actuation;
       }},
      Key(
          "lid.num_guides",
          [](auto& p) -> auto& { return p.scene.lid.num_guides; }, integer),
      Key(
          "scene.taxels_per_finger",
          [](auto& p) -> auto& { return p.scene.taxels_per_finger; }, integer),
      Key(
          "scene.timestep", [](auto& p) -> auto& { return p.scene.timestep; },
          number),
      Key(
          "tactile.encoder", [](auto& p) -> auto& { return p.tactile.encoder; },
          text),
      Key(
          "tactile.epsilon", [](auto& p) -> auto& { return p.tactile.epsilon; },
          number),
      {"tactile.observation",
       [](const EnvParams& p) {
         return std::string(TactileObservationName(p.tactile.observation));
       },
       [](const EnvParams& from, EnvParams& to) {
         to.tactile.observation = from.tactile.observation;
       }},
      Key(
          "tactile.pressure_full_scale",
          [](auto& p) -> auto& { return p.tactile.pressure.full_scale; },
          number),
  };
  return kKeys;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> PolicyInterface(
    const EnvParams& env) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const InterfaceKey& k : InterfaceKeys())
    out.emplace_back(k.key, k.show(env));
  return out;
}

std::string FirstInterfaceDifference(const EnvParams& trained,
                                     const EnvParams& now) {
  for (const InterfaceKey& k : InterfaceKeys()) {
    const std::string a = k.show(trained), b = k.show(now);
    if (a == b) continue;
    std::string difference = k.key;
    difference += ": " + a;
    difference += " in training, " + b;
    return difference + " now";
  }
  return "";
}

void AdoptPolicyInterface(const EnvParams& trained, EnvParams& env) {
  // control.episode_seconds stays the env's: in seconds, it keeps its length.
  for (const InterfaceKey& k : InterfaceKeys()) k.copy(trained, env);
}

}  // namespace t2m::sim
