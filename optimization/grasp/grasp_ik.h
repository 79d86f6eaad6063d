// Grasp synthesis by bounded nonlinear least squares (Ceres) on the shared
// grasp residual (sim/kinematics/grasp_residual.h): joint angles that put
// each fingertip's pad on the rim at a target squeeze depth, within joint
// limits, pulled toward the starting pose, from several approach points.
// Used for the gait's contact keyframes; the env's pre-grasp uses the damped
// least-squares solver on the same residual.
#ifndef T2M_OPTIMIZATION_GRASP_GRASP_IK_H_
#define T2M_OPTIMIZATION_GRASP_GRASP_IK_H_

#include <array>

#include "optimization/gait/rim_geometry.h"
#include "sim/kinematics/grasp_pose.h"
#include "sim/kinematics/grasp_residual.h"

namespace t2m::optimization {

using sim::FingerTarget;
using sim::GraspTargets;
using sim::RestPose;
using sim::TipCenters;

struct GraspIkParams {
  double squeeze = -0.004;        // m, pad offset along the rim normal (< 0 in)
  double height_fraction = 0.25;  // contact height: 0 bottom, 1 top of the side
  // Weight of the tip-end point (keeps the pad flat against the side) in the
  // first solve; a second solve then places the pad exactly.
  double orientation_weight = 0.5;
  double regularization = 1e-3;  // m/rad, pull toward the starting pose
  int max_iterations = 100;
  double tolerance = 1e-4;  // m, a pad counts as placed within this
  // Start each finger from the approach points (sim::kApproaches; needed
  // from a pose far from the lid; skip when warm-starting from a nearby one).
  bool approach = true;
};

// Targets for pads on the rim at lid-frame polar angles `rim_angles`, with
// the lid turned by `lid_angle` (rad). Every finger is active.
GraspTargets RimGraspTargets(
    const sim::Scene& scene,
    const std::array<double, sim::kNumFingers>& rim_angles, double lid_angle,
    const GraspIkParams& params);

struct GraspIkResult {
  sim::JointValues q{};
  std::array<double, sim::kNumFingers> pad_error{};  // m, centre to target
  double worst_error = 0;                            // m, over active fingers
  int iterations = 0;                                // Ceres, all solves
  bool converged = false;  // every active pad within tolerance
};

// Solves every active finger from `start` (an independent problem per
// finger). Uses `scratch` as workspace; its qpos is overwritten.
GraspIkResult SolveGraspIk(const sim::Scene& scene, mjData* scratch,
                           const GraspTargets& targets,
                           const sim::JointValues& start,
                           const GraspIkParams& params = {});

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GRASP_GRASP_IK_H_
