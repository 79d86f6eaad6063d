// Taxel signals computed from joint positions alone: forward kinematics of
// the measured hand with the lid's model at an assumed angle, then the same
// taxel-to-lid distances the simulated sensors report. For a hand whose own
// sensors are not the simulated taxels (the real Shadow Hand): the policy
// then sees contact as the model predicts it, not as it is (no squeeze, no
// slip), which is exact only for rigid contact and a lid where it is assumed.
#ifndef T2M_SIM_SENSING_KINEMATIC_TACTILE_H_
#define T2M_SIM_SENSING_KINEMATIC_TACTILE_H_

#include "sim/scene/scene.h"
#include "sim/sensing/tactile.h"

namespace t2m::sim {

class KinematicTactile {
 public:
  // `scene` must outlive this; `epsilon` (m) as the env's tactile.epsilon.
  KinematicTactile(const Scene& scene, double epsilon);

  // Readings for finger joints `q` (policy order) and the lid at
  // `lid_angle` (rad, the scene's zero is the start).
  void Estimate(const JointValues& q, double lid_angle, TactileReadings& out);

 private:
  const Scene& scene_;
  double epsilon_;
  DataPtr data_;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_SENSING_KINEMATIC_TACTILE_H_
