// Grasp poses around the lid: where each fingertip meets the rim, and the
// joint angles that put every pad there (by FingerIk on the shared grasp
// residual). The four fingers take
// the far side of the rim (+x), each at the rim point level with its knuckle;
// the thumb opposes them on the near side.
#ifndef T2M_SIM_KINEMATICS_GRASP_POSE_H_
#define T2M_SIM_KINEMATICS_GRASP_POSE_H_

#include <array>

#include "sim/kinematics/grasp_residual.h"
#include "sim/scene/scene.h"

namespace t2m::sim {

struct GraspParams {
  // Pad offset along the rim's outward normal (m): > 0 hovers clear of the
  // rim (pre-grasp), < 0 presses into it (squeeze).
  double standoff = 0.005;
  double height_fraction = 0.5;  // contact height: 0 bottom, 1 top of the side
  double lid_angle = 0.0;        // rad, current lid angle (rim rotates with it)
  // Measure the standoff from the polygon's circumscribed circle instead of
  // its side, so that the lid's corners can turn past the hovering pads.
  bool clear_corners = false;
};

// The pre-grasp: pads `standoff` outside the lid's circumscribed circle
// (any lid angle is safe), level with the top edge of the side.
GraspParams PregraspParams(double standoff, double lid_angle = 0.0);

// Polar angle of each finger's contact point on the rim, in the lid frame.
std::array<double, kNumFingers> ContactAngles(const Scene& scene);

// World position of a finger's grasp target: the rim point at the contact
// height, moved out along the rim normal by `outward` (m).
Vec3 GraspTarget(const Scene& scene, Finger finger, const GraspParams& params,
                 double outward);

// Joint angles (kHandJoints order) of the grasp; uses `scratch` as workspace
// (its qpos is overwritten). Also returns the worst pad error (m).
JointValues SolveGraspPose(const Scene& scene, mjData* scratch,
                           const GraspParams& params,
                           double* worst_error = nullptr);

// The hand's rest pose (qpos0), a neutral start for grasp IK.
JointValues RestPose(const Scene& scene);

// Capsule-centre positions of every fingertip for a hand pose (world, m);
// `scratch`'s qpos is overwritten.
std::array<Vec3, kNumFingers> TipCenters(const Scene& scene, mjData* scratch,
                                         const JointValues& q);

}  // namespace t2m::sim

#endif  // T2M_SIM_KINEMATICS_GRASP_POSE_H_
