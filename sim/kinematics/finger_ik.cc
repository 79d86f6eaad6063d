#include "sim/kinematics/finger_ik.h"

#include <algorithm>
#include <cmath>

namespace t2m::sim {

FingerIkResult SolveFingerIk(const Scene& scene, mjData* d, Finger finger,
                             const std::vector<IkPoint>& points,
                             const FingerIkParams& params) {
  const mjModel* m = scene.model();
  const SceneIndex& index = scene.index();
  const std::vector<int> joints = FingerJoints(finger);
  const int n = static_cast<int>(joints.size());
  const int rows = 3 * static_cast<int>(points.size());
  std::vector<mjtNum> jacp(3 * m->nv), jac(rows * n), residual(rows), step(n);
  std::vector<mjtNum> jjt(rows * rows), y(rows);

  FingerIkResult result;
  for (result.iterations = 0;; ++result.iterations) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    SiteResidual(scene, d, joints, points, residual.data(), jac.data(),
                 jacp.data());
    double worst = 0;
    for (size_t p = 0; p < points.size(); ++p) {
      const double dist = mju_norm3(&residual[3 * p]) / points[p].weight;
      if (p == 0) result.error = dist;
      worst = std::max(worst, dist);
    }
    if (worst < params.tolerance || result.iterations >= params.max_iterations)
      break;
    // Δq = −Jᵀ (J Jᵀ + λ² I)⁻¹ r.
    mju_mulMatMatT(jjt.data(), jac.data(), jac.data(), rows, n, rows);
    for (int r = 0; r < rows; ++r)
      jjt[r * rows + r] += params.damping * params.damping;
    mju_cholFactor(jjt.data(), rows, 0);
    mju_cholSolve(y.data(), jjt.data(), residual.data(), rows);
    mju_mulMatTVec(step.data(), jac.data(), y.data(), rows, n);
    for (int c = 0; c < n; ++c) {
      const auto& spec = kHandJoints[joints[c]];
      double& q = d->qpos[index.joint_qpos[joints[c]]];
      q = std::clamp(
          q + std::clamp(-step[c], -params.max_step, params.max_step),
          spec.lower, spec.upper);
    }
  }
  return result;
}

FingerIkResult SolveFingerIk(const Scene& scene, mjData* data, Finger finger,
                             const Vec3& target, const FingerIkParams& params) {
  const int site = scene.index().pad_site[static_cast<int>(finger)];
  return SolveFingerIk(scene, data, finger, {IkPoint{site, target, 1.0}},
                       params);
}

}  // namespace t2m::sim
