// The right Shadow Hand from ../shared/specs/shadow-hand.md with primitive
// collision geoms only. Palm frame: fingers along +z, flexion towards -y
// (the palm faces -y). The palm is mounted palm-down, fingers along world +x.
#include <cmath>
#include <string>

#include "common/fingertip.h"
#include "sim/scene/scene_builder.h"
#include "sim/scene/shadow_hand_spec.h"

namespace t2m::sim {
namespace {

// The distal capsule (common/fingertip.h): radius, and its axis from z =
// kTipStart to kTipEnd (plus the radius caps).
constexpr double kTipRadius = common::kFingertipRadius;
constexpr double kTipStart = common::kFingertipAxisStart;
constexpr double kTipEnd = common::kFingertipAxisEnd;

XmlElement& AddBody(XmlElement& parent, const std::string& name,
                    std::initializer_list<double> pos) {
  return parent.Add("body").Set("name", name).Set("pos", pos);
}

void AddJoint(XmlElement& body, const std::string& name,
              std::initializer_list<double> axis) {
  for (const auto& j : kHandJoints) {
    if (name == j.name) {
      body.Add("joint")
          .Set("name", name)
          .Set("axis", axis)
          .Set("range", {j.lower, j.upper})
          .Set("class", "hand");
      return;
    }
  }
}

void AddCapsule(XmlElement& body, double radius, double half_length,
                std::initializer_list<double> pos, double mass) {
  body.Add("geom")
      .Set("type", "capsule")
      .Set("size", {radius, half_length})
      .Set("pos", pos)
      .Set("mass", mass)
      .Set("class", "hand");
}

void AddInertial(XmlElement& body, double mass) {
  body.Add("inertial")
      .Set("pos", {0, 0, 0})
      .Set("mass", mass)
      .Set("diaginertia", {1e-6, 1e-6, 1e-6});
}

// Distal link: pad capsule, the pad site and k taxel sites on the -y face
// (a grid of up to two columns at ±25° around the capsule axis).
void AddFingertip(XmlElement& distal, Finger finger, double mass, int k) {
  distal.Add("geom")
      .Set("name", std::string("rh_") + FingerCode(finger) + "_tip")
      .Set("type", "capsule")
      .Set("fromto", {0, 0, kTipStart, 0, 0, kTipEnd})
      .Set("size", {kTipRadius})
      .Set("mass", mass)
      .Set("class", "hand");
  const double mid = common::kFingertipAxisMid;
  distal.Add("site")
      .Set("name", PadSiteName(finger))
      .Set("pos", {0, -kTipRadius, mid})
      .Set("size", {0.002})
      .Set("group", 4);
  // Points on the capsule axis: behind the pad centre and near the tip end.
  // Grasp IK places these so that the whole pad, not just one point, is
  // where it should be.
  distal.Add("site")
      .Set("name", std::string("rh_") + FingerCode(finger) + "_tipcenter")
      .Set("pos", {0, 0, mid})
      .Set("size", {0.001})
      .Set("group", 5);
  distal.Add("site")
      .Set("name", std::string("rh_") + FingerCode(finger) + "_tipend")
      .Set("pos", {0, 0, kTipEnd})
      .Set("size", {0.001})
      .Set("group", 5);
  const int cols = k >= 4 ? 2 : 1;
  const int rows = (k + cols - 1) / cols;
  const double span = (kTipEnd + 0.004) - (kTipStart - 0.002);
  for (int j = 0; j < k; ++j) {
    const int row = j / cols, col = j % cols;
    const double phi = cols == 1 ? 0.0 : (col == 0 ? -0.436 : 0.436);
    const double z = kTipStart - 0.002 + span * (row + 0.5) / rows;
    distal.Add("site")
        .Set("name", TaxelSiteName(finger, j))
        .Set("pos",
             {kTipRadius * std::sin(phi), -kTipRadius * std::cos(phi), z})
        .Set("size", {0.0012})
        .Set("rgba", {1, 0.9, 0.1, 1})
        .Set("group", 4);
  }
}

// FF/MF/RF/LF from the knuckle down.
void AddFinger(XmlElement& parent, Finger finger,
               std::initializer_list<double> base, double j4_axis_sign, int k) {
  const std::string code = std::string("rh_") + FingerCode(finger);
  XmlElement& knuckle = AddBody(parent, code + "knuckle", base);
  AddInertial(knuckle, 0.008);
  AddJoint(knuckle, code + "J4", {0, j4_axis_sign, 0});
  XmlElement& proximal = AddBody(knuckle, code + "proximal", {0, 0, 0});
  AddJoint(proximal, code + "J3", {1, 0, 0});
  AddCapsule(proximal, 0.009, 0.02, {0, 0, 0.025}, 0.03);
  XmlElement& middle = AddBody(proximal, code + "middle", {0, 0, 0.045});
  AddJoint(middle, code + "J2", {1, 0, 0});
  AddCapsule(middle, 0.009, 0.0125, {0, 0, 0.0125}, 0.017);
  XmlElement& distal = AddBody(middle, code + "distal", {0, 0, 0.025});
  AddJoint(distal, code + "J1", {1, 0, 0});
  AddFingertip(distal, finger, 0.013, k);
}

void AddThumb(XmlElement& palm, int k) {
  XmlElement& base = AddBody(palm, "rh_thbase", {0.034, -0.00858, 0.029});
  base.Set("quat", {0.92388, 0, 0.382683, 0});
  AddJoint(base, "rh_THJ5", {0, 0, -1});
  base.Add("geom")
      .Set("type", "sphere")
      .Set("size", {0.013})
      .Set("mass", 0.01)
      .Set("class", "hand");
  XmlElement& proximal = AddBody(base, "rh_thproximal", {0, 0, 0});
  AddJoint(proximal, "rh_THJ4", {1, 0, 0});
  AddCapsule(proximal, 0.0105, 0.009, {0, 0, 0.02}, 0.04);
  XmlElement& hub = AddBody(proximal, "rh_thhub", {0, 0, 0.038});
  AddJoint(hub, "rh_THJ3", {1, 0, 0});
  hub.Add("geom")
      .Set("type", "sphere")
      .Set("size", {0.011})
      .Set("mass", 0.005)
      .Set("class", "hand");
  XmlElement& middle = AddBody(hub, "rh_thmiddle", {0, 0, 0});
  AddJoint(middle, "rh_THJ2", {0, -1, 0});
  AddCapsule(middle, 0.009, 0.009, {0, 0, 0.012}, 0.015);
  middle.Add("geom")
      .Set("type", "sphere")
      .Set("size", {0.01})
      .Set("pos", {0, 0, 0.03})
      .Set("mass", 0.005)
      .Set("class", "hand");
  XmlElement& distal = AddBody(middle, "rh_thdistal", {0, 0, 0.032});
  distal.Set("quat", {0.70710678, 0, 0, -0.70710678});
  AddJoint(distal, "rh_THJ1", {1, 0, 0});
  AddFingertip(distal, Finger::kThumb, 0.017, k);
}

// The real hand's coupled fingers: per FF..LF a fixed tendon J0 = J1 + J2
// driven by one position actuator, and a limited tendon J2 - J1 >= 0 (the
// tendon keeps J1 <= J2). J0's gain is half a joint's, as in the public
// model (0.5 against kp 1), over a ctrl range of J1's plus J2's.
void AddCoupledFingers(const SceneParams& p, XmlElement& tendon,
                       XmlElement& actuator) {
  for (const char* code : kCoupledFingerCodes) {
    const std::string prefix = std::string("rh_") + code;
    XmlElement& j0 = tendon.Add("fixed").Set("name", prefix + "J0");
    j0.Add("joint").Set("joint", prefix + "J1").Set("coef", 1);
    j0.Add("joint").Set("joint", prefix + "J2").Set("coef", 1);
    XmlElement& order = tendon.Add("fixed")
                            .Set("name", prefix + "J1_below_J2")
                            .Set("limited", "true")
                            .Set("range", {0.0, 1.571});
    order.Add("joint").Set("joint", prefix + "J2").Set("coef", 1);
    order.Add("joint").Set("joint", prefix + "J1").Set("coef", -1);
    actuator.Add("position")
        .Set("name", "A_" + prefix + "J0")
        .Set("tendon", prefix + "J0")
        .Set("kp", kCoupledJ0Kp * p.hand.kp_scale)
        .Set("ctrllimited", "true")
        .Set("ctrlrange", {0.0, 3.142})
        .Set("forcelimited", "true")
        .Set("forcerange", {-kCoupledJ0ForceLimit * p.hand.force_limit_scale,
                            kCoupledJ0ForceLimit * p.hand.force_limit_scale});
  }
}

void AddHandDefaults(const SceneParams& p, XmlElement& root_default) {
  XmlElement& hand = root_default.Add("default").Set("class", "hand");
  hand.Add("joint")
      .Set("type", "hinge")
      .Set("limited", "true")
      .Set("damping", p.hand.joint_damping)
      .Set("armature", p.hand.joint_armature)
      .Set("frictionloss", p.hand.joint_friction_loss);
  // contype 1 / conaffinity 0: the hand collides with the lid and bottle
  // (conaffinity 1) but never with itself, which keeps collision cheap.
  XmlElement& geom = hand.Add("geom");
  geom.Set("contype", 1)
      .Set("conaffinity", 0)
      .Set("condim", 3)
      .Set("friction", {p.fingertip_friction, 0.005, 0.0001})
      .Set("rgba", {0.25, 0.25, 0.28, 1});
  // Written only when not MuJoCo's defaults, so the default scene's XML
  // (and every trained policy's scene) stays as it was.
  const HandMountParams defaults;
  if (p.hand.contact_timeconst != defaults.contact_timeconst ||
      p.hand.contact_dmin != defaults.contact_dmin)
    geom.Set("solref", {p.hand.contact_timeconst, 1.0})
        .Set("solimp", {p.hand.contact_dmin, 0.95, 0.001});
}

}  // namespace

void AddShadowHand(const SceneParams& p, XmlElement& mujoco,
                   XmlElement& defaults, XmlElement& worldbody,
                   XmlElement& actuator) {
  AddHandDefaults(p, defaults);
  const auto& mount = p.hand.palm_position;
  const double top = p.bottle_height + p.lid.height;
  // xyaxes: palm +x -> world +y, palm +y -> world +z, so the palm (-y) faces
  // down and the fingers (+z) point along world +x.
  XmlElement& palm = worldbody.Add("body");
  palm.Set("name", kPalmBodyName)
      .Set("pos", {mount[0] + p.hand.palm_x_per_radius * (p.lid.radius - 0.040),
                   mount[1], top + mount[2]})
      .Set("xyaxes", {0, 1, 0, 0, 0, 1});
  palm.Add("geom")
      .Set("type", "box")
      .Set("size", {0.031, 0.0035, 0.049})
      .Set("pos", {0.011, 0.0085, 0.038})
      .Set("class", "hand");
  palm.Add("geom")
      .Set("type", "box")
      .Set("size", {0.018, 0.0085, 0.049})
      .Set("pos", {-0.002, -0.0035, 0.038})
      .Set("class", "hand");
  const int k = p.taxels_per_finger;
  AddFinger(palm, Finger::kFirst, {0.033, 0, 0.095}, -1, k);
  AddFinger(palm, Finger::kMiddle, {0.011, 0, 0.099}, -1, k);
  AddFinger(palm, Finger::kRing, {-0.011, 0, 0.095}, 1, k);
  XmlElement& metacarpal =
      AddBody(palm, "rh_lfmetacarpal", {-0.033, 0, 0.02071});
  AddJoint(metacarpal, "rh_LFJ5", {0.573576, 0, 0.819152});
  metacarpal.Add("geom")
      .Set("type", "box")
      .Set("size", {0.011, 0.012, 0.025})
      .Set("pos", {0.002, 0, 0.033})
      .Set("mass", 0.03)
      .Set("class", "hand");
  AddFinger(metacarpal, Finger::kLittle, {0, 0, 0.06579}, 1, k);
  AddThumb(palm, k);

  const bool coupled = p.hand.actuation == HandActuation::kCoupled;
  for (const auto& j : kHandJoints) {
    if (coupled && IsCoupledJoint(j.name)) continue;  // driven through J0
    actuator.Add("position")
        .Set("name", std::string("A_") + j.name)
        .Set("joint", j.name)
        .Set("kp", j.kp * p.hand.kp_scale)
        .Set("ctrllimited", "true")
        .Set("ctrlrange", {j.lower, j.upper})
        .Set("forcelimited", "true")
        .Set("forcerange", {-j.force_limit * p.hand.force_limit_scale,
                            j.force_limit * p.hand.force_limit_scale});
  }
  if (coupled) AddCoupledFingers(p, mujoco.Add("tendon"), actuator);
}

}  // namespace t2m::sim
