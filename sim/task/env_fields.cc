#include "sim/task/env_fields.h"

#include <sstream>
#include <stdexcept>

#include "sim/scene/scene_fields.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/reward.h"
#include "sim/task/task_version.h"

namespace t2m::sim {
namespace {

using common::Range;
using Fields = common::ConfigFields<EnvParams>;

void AddControl(Fields& f) {
  f.Number(
      "control.substeps",
      [](EnvParams& p) -> int& { return p.control.substeps; },
      Range::Closed(1, 20), "",
      "physics steps per joint-loop tick (= per policy step at policy_rate 0)");
  f.Number(
      "control.policy_rate",
      [](EnvParams& p) -> double& { return p.control.policy_rate; },
      Range::Closed(0, 1000), "Hz",
      "policy rate (0 = every joint-loop tick; the paper's robot: 10)");
  f.Number(
      "control.joint_ema",
      [](EnvParams& p) -> double& { return p.control.joint_ema; },
      Range::OpenClosed(0, 1), "",
      "per tick, on the held target (1 = none; hwsim's hand.ema: 0.5)");
  f.Flag(
      "control.joint_speed_limit",
      [](EnvParams& p) -> bool& { return p.control.joint_speed_limit; },
      "the real hand's URDF joint speeds (2 rad/s, thumb 4) in the joint "
      "loop: a command moves at most max_velocity x tick per tick");
  f.Number(
      "control.ema", [](EnvParams& p) -> double& { return p.control.ema; },
      Range::OpenClosed(0, 1), "",
      "η of the target smoothing ā = η·a + (1−η)·ā_prev");
  f.Number(
      "control.action_scale",
      [](EnvParams& p) -> double& { return p.control.action_scale; },
      Range::OpenClosed(0, 1), "rad", "joint-target change per unit action");
  f.Number(
      "control.action_clip",
      [](EnvParams& p) -> double& { return p.control.action_clip; },
      Range::OpenClosed(0, 100), "", "|action| clip");
  f.Number(
      "control.episode_seconds",
      [](EnvParams& p) -> double& { return p.control.episode_seconds; },
      Range::OpenClosed(0, 1e6), "s",
      "timeout (truncation), in seconds at any policy rate");
}

void AddReward(Fields& f) {
  f.Custom(
      "reward.variant", "name",
      [](EnvParams& p, const YAML::Node& n) {
        p.reward.variant = ParseRewardVariant(n.as<std::string>());
      },
      [](const EnvParams& p) { return RewardVariantName(p.reward.variant); },
      "tac2motion | cpr_rr | crr_rr | baseline", "the reward's terms");
  for (const RewardWeightField& w : RewardWeightFields())
    f.Number(
        std::string("reward.") + w.key,
        [member = w.weight](EnvParams& p) -> double& {
          return p.reward.*member;
        },
        Range::Closed(0, 1e6), "", w.help);
}

std::string ShapeList(const std::vector<LidShape>& shapes) {
  std::string out;
  for (LidShape s : shapes) out += (out.empty() ? "" : ",") + LidShapeName(s);
  return out.empty() ? "[]" : out;
}

void AddRandomization(Fields& f) {
  using R = RandomizationParams;
  auto r = [](EnvParams& p) -> R& { return p.randomization; };
  f.Flag(
      "randomization.action_noise",
      [r](EnvParams& p) -> bool& { return r(p).action_noise; },
      "Gaussian noise on the policy's actions");
  f.Number(
      "randomization.action_noise_std",
      [r](EnvParams& p) -> double& { return r(p).action_noise_std; },
      Range::Closed(0, 10), "", "its std, on the normalized action");
  f.Flag(
      "randomization.joint_noise",
      [r](EnvParams& p) -> bool& { return r(p).joint_noise; },
      "Gaussian noise on the observed joint positions");
  f.Number(
      "randomization.joint_noise_std",
      [r](EnvParams& p) -> double& { return r(p).joint_noise_std; },
      Range::Closed(0, 1), "rad", "its std");
  f.Flag(
      "randomization.lid_friction",
      [r](EnvParams& p) -> bool& { return r(p).lid_friction; },
      "scale the lid's friction loss per episode");
  f.Number(
      "randomization.lid_friction_min",
      [r](EnvParams& p) -> double& { return r(p).lid_friction_min; },
      Range::OpenClosed(0, 100), "", "lowest scale (<= lid_friction_max)");
  f.Number(
      "randomization.lid_friction_max",
      [r](EnvParams& p) -> double& { return r(p).lid_friction_max; },
      Range::OpenClosed(0, 100), "", "highest scale");
  // A YAML list or a comma-separated string (`--set ...=cylinder,square`).
  f.Custom(
      "randomization.lid_shapes", "list of names",
      [](EnvParams& p, const YAML::Node& n) {
        std::vector<std::string> names;
        if (n.IsSequence()) {
          names = n.as<std::vector<std::string>>();
        } else {
          std::stringstream list(n.as<std::string>());
          for (std::string name; std::getline(list, name, ',');)
            if (!name.empty()) names.push_back(name);
        }
        p.randomization.lid_shapes.clear();
        for (const auto& name : names)
          p.randomization.lid_shapes.push_back(ParseLidShape(name));
      },
      [](const EnvParams& p) { return ShapeList(p.randomization.lid_shapes); },
      "shapes from: " + LidShapeChoices(),
      "shapes drawn per episode ([]: lid.shape only)");
  auto scale = [&f](const std::string& key,
                    std::array<double, 2> RandomizationParams::*member,
                    const std::string& help) {
    f.Interval(
        "randomization." + key,
        [member](EnvParams& p) -> std::array<double, 2>& {
          return p.randomization.*member;
        },
        Range::Closed(0.05, 20), "", help);
  };
  scale("actuator_kp", &R::actuator_kp,
        "per-episode scale on every actuator's gain (baseline code: 0.8-1.1)");
  scale("joint_damping", &R::joint_damping,
        "per-episode scale on hand joint damping (baseline D gain: 0.7-1.2)");
  scale("joint_friction", &R::joint_friction,
        "per-episode scale on hand joint dry friction");
  // MuJoCo takes the larger of two geoms' frictions: scale both to change
  // the pad-lid contact below its nominal.
  scale("fingertip_friction", &R::fingertip_friction,
        "per-episode scale on the distal pads' sliding friction");
  scale("lid_sliding_friction", &R::lid_sliding_friction,
        "per-episode scale on the lid's sliding friction (baseline: "
        "0.75-1.25; a contact uses the larger of pad's and lid's)");
  scale("lid_mass", &R::lid_mass,
        "per-episode scale on the lid's mass and inertia (baseline: 0.8-1.2)");
  f.Number(
      "randomization.lid_position",
      [r](EnvParams& p) -> double& { return r(p).lid_position; },
      Range::Closed(0, 0.02), "m",
      "uniform ± x/y offset of bottle and lid per episode (baseline: "
      "0.02)");
  f.Number(
      "randomization.observation_noise_std",
      [r](EnvParams& p) -> double& { return r(p).observation_noise_std; },
      Range::Closed(0, 1), "",
      "Gaussian noise on every actor observation value, per step");
  f.Number(
      "randomization.action_latency",
      [r](EnvParams& p) -> double& { return r(p).action_latency; },
      Range::ClosedOpen(0, 1), "",
      "probability that a step applies the previous action (baseline: "
      "0.1)");
  f.Number(
      "randomization.frame_latency",
      [r](EnvParams& p) -> double& { return r(p).frame_latency; },
      Range::ClosedOpen(0, 1), "",
      "probability that the actor sees the previous observation "
      "(baseline: 0.1)");
  f.Number(
      "randomization.action_drop",
      [r](EnvParams& p) -> double& { return r(p).action_drop; },
      Range::ClosedOpen(0, 1), "",
      "probability that a step's action is lost (targets hold)");
  f.Flag(
      "randomization.lid_radius",
      [r](EnvParams& p) -> bool& { return r(p).lid_radius; },
      "draw the lid radius per episode from a grid");
  f.Number(
      "randomization.lid_radius_min",
      [r](EnvParams& p) -> double& { return r(p).lid_radius_min; },
      Range::Closed(kMinLidRadius, kMaxLidRadius), "m",
      "grid start (<= lid_radius_max)");
  f.Number(
      "randomization.lid_radius_max",
      [r](EnvParams& p) -> double& { return r(p).lid_radius_max; },
      Range::Closed(kMinLidRadius, kMaxLidRadius), "m", "grid end");
  f.Number(
      "randomization.lid_radius_count",
      [r](EnvParams& p) -> int& { return r(p).lid_radius_count; },
      Range::Closed(1, 16), "", "grid points (one scene each)");
}

void AddInitTactileAndTorque(Fields& f) {
  f.Number(
      "init.pregrasp_standoff",
      [](EnvParams& p) -> double& { return p.init.pregrasp_standoff; },
      Range::ClosedOpen(0, 0.03), "m",
      "pads hover this far outside the rim at reset");
  f.Number(
      "init.joint_range",
      [](EnvParams& p) -> double& { return p.init.joint_range; },
      Range::ClosedOpen(0, 0.5), "rad", "uniform ± noise on the pre-grasp");
  f.Number(
      "init.lid_angle_range",
      [](EnvParams& p) -> double& { return p.init.lid_angle_range; },
      Range::Closed(0, 100), "rad", "uniform ± initial lid angle");
  f.Number(
      "tactile.epsilon",
      [](EnvParams& p) -> double& { return p.tactile.epsilon; },
      Range::Open(0, 0.05), "m", "contact threshold ε");
  f.Custom(
      "tactile.encoder", "name or file",
      [](EnvParams& p, const YAML::Node& n) {
        p.tactile.encoder = n.as<std::string>();
      },
      [](const EnvParams& p) { return p.tactile.encoder; },
      "pooled | identity | <file>.pt | <policy.pt>#tactile_encoder",
      "the actor's tactile encoder (sim/sensing/tactile_encoder_registry.h)");
  f.Custom(
      "tactile.observation", "name",
      [](EnvParams& p, const YAML::Node& n) {
        // One list of the values: the names are TactileObservationName's.
        const std::string v = n.as<std::string>();
        for (TactileObservation o :
             {TactileObservation::kDistance, TactileObservation::kContact,
              TactileObservation::kPressure})
          if (v == TactileObservationName(o)) {
            p.tactile.observation = o;
            return;
          }
        throw std::invalid_argument("tactile.observation '" + v +
                                    "': expected distance, contact or "
                                    "pressure");
      },
      [](const EnvParams& p) {
        return std::string(TactileObservationName(p.tactile.observation));
      },
      "distance | contact | pressure",
      "the actor's tactile input: taxel distances, contact only (clamped to "
      "ε), or one pressure reading per fingertip (the real hand's PST)");
  f.Number(
      "tactile.pressure_full_scale",
      [](EnvParams& p) -> double& { return p.tactile.pressure.full_scale; },
      Range::OpenClosed(0, 1000), "N",
      "pad normal force at which the pressure reading saturates (1.0)");
  f.Number(
      "tactile.pressure_gain",
      [](EnvParams& p) -> double& { return p.tactile.pressure.gain; },
      Range::Closed(0, 100), "",
      "pressure sensor calibration: reading = gain · (F + noise) / full scale");
  f.Number(
      "tactile.pressure_noise",
      [](EnvParams& p) -> double& { return p.tactile.pressure.noise_std; },
      Range::Closed(0, 100), "N",
      "Gaussian noise std of each pressure reading");
  f.Number(
      "termination_distance",
      [](EnvParams& p) -> double& { return p.termination_distance; },
      Range::OpenClosed(0, 1), "m",
      "ρ: fingertips farther than this end the episode (> tactile.epsilon)");
  // `virtual_torque: auto|on|off`, or a section with `mode` and the details.
  auto mode = [](EnvParams& p, const YAML::Node& n) {
    const std::string v = n.as<std::string>();
    bool flag = false;
    if (v == "auto")
      p.virtual_torque.mode = VirtualTorqueMode::kAuto;
    else if (YAML::convert<bool>::decode(n, flag))
      p.virtual_torque.mode =
          flag ? VirtualTorqueMode::kOn : VirtualTorqueMode::kOff;
    else
      throw std::invalid_argument("virtual_torque '" + v +
                                  "': expected auto, on or off");
  };
  f.Custom(
      "virtual_torque.mode", "name", mode,
      [](const EnvParams& p) {
        switch (p.virtual_torque.mode) {
          case VirtualTorqueMode::kOn:
            return std::string("on");
          case VirtualTorqueMode::kOff:
            return std::string("off");
          case VirtualTorqueMode::kAuto:
            break;
        }
        return std::string("auto");
      },
      "auto | on | off",
      "the soft-finger virtual torque (auto: on but for the baseline)");
  f.Alias("virtual_torque", mode);
  f.Custom(
      "virtual_torque.integrator", "name",
      [](EnvParams& p, const YAML::Node& n) {
        const std::string v = n.as<std::string>();
        if (v == "exact")
          p.virtual_torque.model.integrator =
              model::SoftFingerIntegrator::kExact;
        else if (v == "cvode")
          p.virtual_torque.model.integrator =
              model::SoftFingerIntegrator::kCvode;
        else
          throw std::invalid_argument("virtual_torque.integrator '" + v +
                                      "': expected exact or cvode");
      },
      [](const EnvParams& p) {
        return std::string(p.virtual_torque.model.integrator ==
                                   model::SoftFingerIntegrator::kCvode
                               ? "cvode"
                               : "exact");
      },
      "exact | cvode",
      "the bristle states' integration: closed form, or CVODE (the "
      "reference)");
  f.Number(
      "virtual_torque.max_torque",
      [](EnvParams& p) -> double& { return p.virtual_torque.max_torque; },
      Range::OpenClosed(0, 10), "N·m", "clamp on the virtual torque");
  f.Number(
      "virtual_torque.mu",
      [](EnvParams& p) -> double& {
        return p.virtual_torque.model.tangential.mu;
      },
      Range::Above(0), "", "soft-finger friction coefficient");
  f.Number(
      "virtual_torque.sigma0",
      [](EnvParams& p) -> double& {
        return p.virtual_torque.model.tangential.sigma0;
      },
      Range::Above(0), "1/m", "LuGre bristle stiffness per newton of load");
}

Fields MakeEnvFields() {
  Fields f;
  // Read first by env_config.cc: the version picks the defaults the other
  // keys apply over.
  f.Number(
      "task.version", [](EnvParams& p) -> int& { return p.task_version; },
      Range::Closed(kFirstTaskVersion, LatestTaskVersion()), "",
      "the task's defaults: 1 = v1 (60 Hz, light lid), 2 = the 10 Hz "
      "robot-rate task, 3 = the paper's simulation (sim/task/versions/)");
  f.Include(SceneFields(),
            [](EnvParams& p) -> SceneParams& { return p.scene; });
  AddControl(f);
  AddReward(f);
  AddRandomization(f);
  AddInitTactileAndTorque(f);
  return f;
}

}  // namespace

const common::ConfigFields<EnvParams>& EnvFields() {
  static const Fields fields = MakeEnvFields();
  return fields;
}

std::string EnvConfigReference() { return EnvFields().Reference(EnvParams{}); }

}  // namespace t2m::sim
