#include "sim/task/env_fields.h"

#include <sstream>
#include <stdexcept>

#include "sim/scene/scene_fields.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/reward.h"

namespace t2m::sim {
namespace {

using common::Range;
using Fields = common::ConfigFields<EnvParams>;

void AddControl(Fields& f) {
  f.Number(
      "control.substeps",
      [](EnvParams& p) -> int& { return p.control.substeps; },
      Range::Closed(1, 20), "", "physics steps per policy step");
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
      "control.max_episode_steps",
      [](EnvParams& p) -> int& { return p.control.max_episode_steps; },
      Range::AtLeast(1), "policy steps", "timeout (truncation)");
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
