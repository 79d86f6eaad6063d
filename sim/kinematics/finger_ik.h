// Damped least-squares inverse kinematics for one finger on MuJoCo
// Jacobians: several (site, target) pairs solved together in the least-squares
// sense. Used to build grasp poses and by the reachability tests.
#ifndef T2M_SIM_KINEMATICS_FINGER_IK_H_
#define T2M_SIM_KINEMATICS_FINGER_IK_H_

#include <array>
#include <vector>

#include "sim/scene/scene.h"

namespace t2m::sim {

struct FingerIkParams {
  int max_iterations = 200;
  double damping = 0.01;    // λ of (JJᵀ + λ²I), m
  double tolerance = 2e-4;  // m, stop when every point is this close
  double max_step = 0.2;    // rad, per-iteration joint step bound
};

struct IkPoint {
  int site = -1;                   // a site on the finger
  std::array<double, 3> target{};  // world, m
  double weight = 1.0;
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
                             const std::array<double, 3>& target,
                             const FingerIkParams& params = {});

}  // namespace t2m::sim

#endif  // T2M_SIM_KINEMATICS_FINGER_IK_H_
