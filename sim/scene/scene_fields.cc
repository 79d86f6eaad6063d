#include "sim/scene/scene_fields.h"

namespace t2m::sim {
namespace {

using common::Range;
using Fields = common::ConfigFields<SceneParams>;

Fields MakeSceneFields() {
  Fields f;
  f.Custom(
      "lid.shape", "name",
      [](SceneParams& p, const YAML::Node& n) {
        p.lid.shape = ParseLidShape(n.as<std::string>());
      },
      [](const SceneParams& p) { return LidShapeName(p.lid.shape); },
      LidShapeChoices(), "the lid's cross-section (sim/scene/lid_shape.h)");
  f.Number(
      "lid.radius", [](SceneParams& p) -> double& { return p.lid.radius; },
      Range::Closed(kMinLidRadius, kMaxLidRadius), "m",
      "cylinder radius, or the polygon's inscribed radius");
  f.Number(
      "lid.height", [](SceneParams& p) -> double& { return p.lid.height; },
      Range::Closed(0.005, 0.05), "m", "lid height");
  f.Number(
      "lid.mass", [](SceneParams& p) -> double& { return p.lid.mass; },
      Range::Above(0), "kg", "lid mass");
  f.Number(
      "lid.friction", [](SceneParams& p) -> double& { return p.lid.friction; },
      Range::OpenClosed(0, 10), "",
      "sliding friction coefficient against the fingertips");
  f.Number(
      "lid.stiffness",
      [](SceneParams& p) -> double& { return p.lid.stiffness; },
      Range::AtLeast(0), "N·m/rad",
      "hinge spring (0: a cap has none), referenced to the start angle");
  f.Number(
      "lid.damping", [](SceneParams& p) -> double& { return p.lid.damping; },
      Range::Closed(0, 100), "N·m·s/rad", "hinge damping");
  f.Number(
      "lid.friction_loss",
      [](SceneParams& p) -> double& { return p.lid.friction_loss; },
      Range::AtLeast(0), "N·m",
      "hinge dry friction, nominal (randomization scales it)");
  f.Number(
      "lid.armature", [](SceneParams& p) -> double& { return p.lid.armature; },
      Range::Above(0), "kg·m²", "hinge rotor inertia (thread and seal)");
  f.Number(
      "lid.brake_torque",
      [](SceneParams& p) -> double& { return p.lid.brake_torque; },
      Range::Closed(0, 10), "N·m",
      "extra dry friction of the hinge: the baseline code's brake pad "
      "(0.3 N on a 2 cm pad: 0.003)");
  f.Number(
      "lid.max_speed",
      [](SceneParams& p) -> double& { return p.lid.max_speed; },
      Range::Closed(0, 1000), "rad/s",
      "hinge speed limit (0 = none; the baseline code's cap: 3)");
  f.Number(
      "lid.num_guides", [](SceneParams& p) -> int& { return p.lid.num_guides; },
      Range::Closed(1, 256), "", "contact guides evenly spaced on the rim");
  f.Number(
      "lid.guide_half_size",
      [](SceneParams& p) -> double& { return p.lid.guide_half_size; },
      Range::Open(0, 0.01), "m", "half edge of each guide box");
  f.Number(
      "scene.taxels_per_finger",
      [](SceneParams& p) -> int& { return p.taxels_per_finger; },
      Range::Closed(1, 64), "", "taxel sites k on each distal pad");
  f.Number(
      "scene.max_contacts",
      [](SceneParams& p) -> int& { return p.max_contacts; },
      Range::Closed(1, 10000), "", "MuJoCo nconmax (per-step buffer)");
  f.Number(
      "scene.max_constraint_rows",
      [](SceneParams& p) -> int& { return p.max_constraint_rows; },
      Range::Closed(1, 10000), "", "MuJoCo njmax (per-step buffer)");
  f.Number(
      "scene.timestep", [](SceneParams& p) -> double& { return p.timestep; },
      // Below 0.1 ms an episode spans microseconds: the lid cannot turn.
      Range::Closed(1e-4, 0.02), "s", "physics step");
  f.Number(
      "scene.fingertip_friction",
      [](SceneParams& p) -> double& { return p.fingertip_friction; },
      Range::OpenClosed(0, 10), "", "sliding friction of the fingertips");
  f.Number(
      "scene.bottle_height",
      [](SceneParams& p) -> double& { return p.bottle_height; },
      Range::Open(0.02, 1), "m", "height of the lid's bottom face");
  f.Number(
      "hand.joint_damping",
      [](SceneParams& p) -> double& { return p.hand.joint_damping; },
      Range::Closed(0, 100), "N·m·s/rad", "damping of every hand joint");
  f.Number(
      "hand.joint_armature",
      [](SceneParams& p) -> double& { return p.hand.joint_armature; },
      Range::OpenClosed(0, 1), "kg·m²", "armature of every hand joint");
  f.Number(
      "hand.kp_scale",
      [](SceneParams& p) -> double& { return p.hand.kp_scale; },
      Range::Closed(0.1, 10), "", "scale on every position actuator's gain");
  f.Number(
      "hand.force_limit_scale",
      [](SceneParams& p) -> double& { return p.hand.force_limit_scale; },
      Range::Closed(0.1, 10), "", "scale on every actuator's force limit");
  f.Number(
      "hand.joint_friction_loss",
      [](SceneParams& p) -> double& { return p.hand.joint_friction_loss; },
      Range::Closed(0, 10), "N·m", "dry friction of every hand joint");
  f.Custom(
      "hand.actuation", "name",
      [](SceneParams& p, const YAML::Node& n) {
        p.hand.actuation = ParseHandActuation(n.as<std::string>());
      },
      [](const SceneParams& p) { return HandActuationName(p.hand.actuation); },
      "independent | coupled",
      "J1/J2 of FF..LF: 22 actuators, or the real hand's tendon J0 = J1 + J2");
  f.Number(
      "hand.contact_timeconst",
      [](SceneParams& p) -> double& { return p.hand.contact_timeconst; },
      Range::Closed(0.004, 0.2), "s",
      "the hand's contact solref time constant (larger: softer)");
  f.Number(
      "hand.contact_dmin",
      [](SceneParams& p) -> double& { return p.hand.contact_dmin; },
      Range::Closed(0.1, 0.95), "",
      "the hand's contact solimp dmin (smaller: softer at first touch)");
  return f;
}

}  // namespace

const common::ConfigFields<SceneParams>& SceneFields() {
  static const Fields fields = MakeSceneFields();
  return fields;
}

std::string FirstSceneDifference(const SceneParams& a, const SceneParams& b) {
  for (const auto& f : SceneFields().fields()) {
    if (!f.listed) continue;
    const std::string x = f.show(a), y = f.show(b);
    if (x != y) {
      std::string difference = f.key;
      difference.append(": ").append(x).append(" vs ").append(y);
      return difference;
    }
  }
  if (a.hand.palm_position != b.hand.palm_position ||
      a.hand.palm_x_per_radius != b.hand.palm_x_per_radius ||
      a.hand.thumb_contact_angle != b.hand.thumb_contact_angle)
    return "the hand mount (palm position, thumb contact angle)";
  return "";
}

}  // namespace t2m::sim
