// Parameters of the generated lid-twisting scene. Units: metres, kilograms,
// seconds, radians, N·m. Their config keys, ranges and help are declared in
// scene_fields.cc; Validate() throws std::invalid_argument naming the
// offending key.
#ifndef T2M_SIM_SCENE_SCENE_PARAMS_H_
#define T2M_SIM_SCENE_SCENE_PARAMS_H_

#include <array>
#include <string>

#include "sim/scene/lid_shape.h"

namespace t2m::sim {

// The lid sizes the hand mount and grasp support (reachability_test.cc).
inline constexpr double kMinLidRadius = 0.030;  // m
inline constexpr double kMaxLidRadius = 0.045;  // m

struct LidParams {
  LidShape shape = LidShape::kCylinder;
  // Cylinder radius, or for square/hexagon the inscribed radius (centre to
  // the middle of a side, i.e. the square's half-width). [0.030, 0.045] m.
  double radius = 0.040;
  double height = 0.020;  // m
  double mass = 0.03;     // kg
  double friction = 1.0;  // sliding friction coefficient against fingertips
  // Hinge about the bottle axis. A bottle cap has no return spring: by
  // default the lid resists by dry friction and damping only, as the
  // baseline code's cap joint does (stiffness 0). The paper's "torsional
  // stiffness 0.5, damping 3.0" are IsaacGym drive gains, not a cap's. A
  // non-zero stiffness is an option; the env then references the spring to
  // each episode's start angle so no episode starts preloaded.
  double stiffness = 0.0;       // N·m/rad
  double damping = 0.03;        // N·m·s/rad
  double friction_loss = 0.02;  // N·m, nominal; the env scales it in [0.9,1.5]
  // Rotor inertia of the hinge (thread and seal), kg·m². Besides realism it
  // keeps MuJoCo's soft dry-friction constraint from creeping under load.
  double armature = 2e-4;
  // The baseline code's cap resistance (Lin et al., twisting-lids): a brake
  // pad (2x2 cm, on a prismatic joint) pressed with a constant 0.3 N whose
  // friction resists the cap's turn, and a 3 rad/s limit on the cap joint.
  // Here the brake is the dry-friction torque it causes (0.3 N x 1.25 x
  // 7.7 mm mean pad radius = 0.003 N·m), added to friction_loss (and scaled
  // with it by the friction randomization, as the baseline scales both),
  // and the limit is a clamp of the hinge speed after every physics step
  // (PhysX enforces a joint's maximum velocity the same way). 0 = none.
  double brake_torque = 0.0;       // N·m
  double max_speed = 0.0;          // rad/s
  int num_guides = 16;             // contact guides evenly spaced on the rim
  double guide_half_size = 0.003;  // m, half edge of each guide box
};

// How the four fingers' J1 and J2 are driven. Independent: one position
// actuator each (the paper's 22-joint hand). Coupled: the real Shadow Hand's
// one motor per finger, a position actuator on the tendon J0 = J1 + J2
// (kp 0.5, the public model's), with a second tendon keeping J1 <= J2; the
// 22 targets still arrive, and their J1 + J2 is J0's command.
enum class HandActuation { kIndependent, kCoupled };
const char* HandActuationName(HandActuation actuation);
HandActuation ParseHandActuation(const std::string& name);

struct HandMountParams {
  // Palm origin in the world, relative to the centre of the lid's top face,
  // for a 40 mm lid. The palm faces down (-z), the fingers point along +x.
  std::array<double, 3> palm_position = {-0.0967, -0.020, 0.030};
  // The arm adapts the mount to the lid: palm x moves by this much per metre
  // of lid radius away from 40 mm (from a grasp scan: -0.11 m at 30 mm,
  // -0.09 m at 45 mm keep the pads on the rim without penetration).
  double palm_x_per_radius = 1.333;  // m/m
  // Polar angle (lid frame, about +z) where the thumb meets the rim; the
  // four fingers take the far side (+x). From a reachability scan over the
  // supported lid sizes (see tests/sim/reachability_test.cc).
  double thumb_contact_angle = 2.0;   // rad
  double joint_damping = 0.05;        // N·m·s/rad
  double joint_armature = 0.0005;     // kg·m²
  double joint_friction_loss = 0.01;  // N·m
  // Scales on every position actuator's gain (kp, and its bias) and force
  // limit (shadow_hand_spec.cc): a hand stiffer or softer than the model.
  double kp_scale = 1.0;
  double force_limit_scale = 1.0;
  HandActuation actuation = HandActuation::kIndependent;
  // Softness of the hand's contacts (solref time constant, solimp's dmin):
  // MuJoCo's defaults; larger / smaller is a softer fingertip.
  double contact_timeconst = 0.02;  // s
  double contact_dmin = 0.9;
};

struct SceneParams {
  LidParams lid;
  HandMountParams hand;
  int taxels_per_finger = 8;      // k sites on each distal pad, >= 1
  double timestep = 1.0 / 120.0;  // s, physics step
  double bottle_height = 0.15;    // m, height of the lid's bottom face
  double fingertip_friction = 1.0;
  // MuJoCo's per-step buffers (nconmax, njmax). Trained policies, random
  // exploration and the MPC peak at 16 contacts and 92 constraint rows
  // (docs/results/paper_table.md), so these leave 2-3x headroom; MuJoCo 2.2
  // touches njmax² doubles of every mjData at creation, so 400 rows cost 2.3 MB
  // per env against 0.7 MB. A step that outgrows them is broken physics
  // (reset).
  int max_contacts = 50;
  int max_constraint_rows = 200;

  void Validate() const;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_SCENE_SCENE_PARAMS_H_
