// The right Shadow Hand's joint table (names, ranges, actuator settings),
// from ../shared/specs/shadow-hand.md. The simulation actuates all 22 finger
// joints independently (J1 and J2 too, as the paper's policy does).
#ifndef T2M_SIM_SCENE_SHADOW_HAND_SPEC_H_
#define T2M_SIM_SCENE_SHADOW_HAND_SPEC_H_

#include <array>
#include <string>

namespace t2m::sim {

enum class Finger { kFirst = 0, kMiddle, kRing, kLittle, kThumb };
inline constexpr int kNumFingers = 5;
inline constexpr int kNumHandJoints = 22;
// One value per hand joint (a pose, targets, velocities), in kHandJoints order.
using JointValues = std::array<double, kNumHandJoints>;

// "FF", "MF", "RF", "LF", "TH".
const char* FingerCode(Finger finger);

struct HandJointSpec {
  const char* name;  // e.g. "rh_FFJ4"
  Finger finger;
  double lower;        // rad
  double upper;        // rad
  double kp;           // position-actuator gain, N·m/rad
  double force_limit;  // N·m
  // rad/s, the real hand's joint speed limit: the `<limit velocity>` of
  // Shadow's URDF (shadow-robot/sr_common, sr_description/hand/xacro):
  // 2.0 on every finger joint, LFJ5 and THJ2; 4.0 on THJ5, THJ4, THJ3, THJ1.
  double max_velocity = 2.0;
};

// Order used everywhere in the toolkit (actions, observations, actuators):
// FF J4..J1, MF J4..J1, RF J4..J1, LF J5..J1, TH J5..J1.
// Gains: stiffer than the public model's kp≈1 so that a 0.1 rad target step
// is tracked within one 60 Hz policy step (time constant damping/kp ≈ 25 ms).
inline constexpr std::array<HandJointSpec, kNumHandJoints> kHandJoints = {{
    {"rh_FFJ4", Finger::kFirst, -0.349, 0.349, 2.0, 1.0},
    {"rh_FFJ3", Finger::kFirst, -0.262, 1.571, 2.0, 1.0},
    {"rh_FFJ2", Finger::kFirst, 0.0, 1.571, 2.0, 1.0},
    {"rh_FFJ1", Finger::kFirst, 0.0, 1.571, 2.0, 1.0},
    {"rh_MFJ4", Finger::kMiddle, -0.349, 0.349, 2.0, 1.0},
    {"rh_MFJ3", Finger::kMiddle, -0.262, 1.571, 2.0, 1.0},
    {"rh_MFJ2", Finger::kMiddle, 0.0, 1.571, 2.0, 1.0},
    {"rh_MFJ1", Finger::kMiddle, 0.0, 1.571, 2.0, 1.0},
    {"rh_RFJ4", Finger::kRing, -0.349, 0.349, 2.0, 1.0},
    {"rh_RFJ3", Finger::kRing, -0.262, 1.571, 2.0, 1.0},
    {"rh_RFJ2", Finger::kRing, 0.0, 1.571, 2.0, 1.0},
    {"rh_RFJ1", Finger::kRing, 0.0, 1.571, 2.0, 1.0},
    {"rh_LFJ5", Finger::kLittle, 0.0, 0.785, 2.0, 1.0},
    {"rh_LFJ4", Finger::kLittle, -0.349, 0.349, 2.0, 1.0},
    {"rh_LFJ3", Finger::kLittle, -0.262, 1.571, 2.0, 1.0},
    {"rh_LFJ2", Finger::kLittle, 0.0, 1.571, 2.0, 1.0},
    {"rh_LFJ1", Finger::kLittle, 0.0, 1.571, 2.0, 1.0},
    {"rh_THJ5", Finger::kThumb, -1.047, 1.047, 3.0, 3.0, 4.0},
    {"rh_THJ4", Finger::kThumb, 0.0, 1.222, 3.0, 2.0, 4.0},
    {"rh_THJ3", Finger::kThumb, -0.209, 0.209, 2.0, 1.0, 4.0},
    {"rh_THJ2", Finger::kThumb, -0.698, 0.698, 2.0, 1.0},
    {"rh_THJ1", Finger::kThumb, -0.262, 1.571, 2.0, 1.0, 4.0},
}};

// Name of the tactile pad site of a finger ("rh_FF_pad") and of its taxel j
// ("rh_FF_taxel_3"): sim/ code finds sensors by these names.
std::string PadSiteName(Finger finger);

// The real hand's coupled fingers (one motor for J1 and J2, commanded as
// J0 = J1 + J2) and the J0 actuator of the coupled scene.
inline constexpr std::array<const char*, 4> kCoupledFingerCodes = {"FF", "MF",
                                                                   "RF", "LF"};
inline constexpr double kCoupledJ0Kp = 0.5;  // N·m/rad, the public model
inline constexpr double kCoupledJ0ForceLimit = 1.0;  // N·m
// True for rh_{FF,MF,RF,LF}J{1,2}.
bool IsCoupledJoint(const std::string& name);
std::string TaxelSiteName(Finger finger, int taxel);

}  // namespace t2m::sim

#endif  // T2M_SIM_SCENE_SHADOW_HAND_SPEC_H_
