// Damped least-squares inverse kinematics for one finger on MuJoCo
// Jacobians, over the shared grasp residual (grasp_residual.h): several
// (site, target) points solved together in the least-squares sense. Builds
// the env's pre-grasp and the scripted keyframes, and serves the
// reachability tests; the gait's keyframes use the Ceres solver
// (optimization/grasp/grasp_ik.h) on the same residual.
#ifndef T2M_SIM_KINEMATICS_FINGER_IK_H_
#define T2M_SIM_KINEMATICS_FINGER_IK_H_

#include <array>
#include <vector>

#include "sim/kinematics/grasp_residual.h"

namespace t2m::sim {

struct FingerIkParams {
  int max_iterations = 200;
  double damping = 0.01;    // λ of (JJᵀ + λ²I), m
  double tolerance = 2e-4;  // m, stop when every point is this close
  double max_step = 0.2;    // rad, per-iteration joint step bound
};

struct FingerIkResult {
  double error = 0;  // m, final distance of the first point to its target
  int iterations = 0;
};

// Moves the joints of `finger` in data->qpos (others untouched, limits
// respected) so that the points approach their targets. Leaves data with
// the final pose's kinematics (mj_kinematics, mj_comPos).
FingerIkResult SolveFingerIk(const Scene& scene, mjData* data, Finger finger,
                             const std::vector<IkPoint>& points,
                             const FingerIkParams& params = {});

// The common case: the finger's pad site to one target.
FingerIkResult SolveFingerIk(const Scene& scene, mjData* data, Finger finger,
                             const Vec3& target,
                             const FingerIkParams& params = {});

}  // namespace t2m::sim

#endif  // T2M_SIM_KINEMATICS_FINGER_IK_H_
