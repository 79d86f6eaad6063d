#include "sim/kinematics/finger_ik.h"

#include <algorithm>
#include <cmath>

namespace t2m::sim {

FingerIkResult SolveFingerIk(const Scene& scene, mjData* d, Finger finger,
                             const std::vector<IkPoint>& points,
                             const FingerIkParams& params) {
  const mjModel* m = scene.model();
  const SceneIndex& index = scene.index();
  std::vector<int> joints;  // indices into kHandJoints
  for (int i = 0; i < kNumHandJoints; ++i)
    if (kHandJoints[i].finger == finger) joints.push_back(i);
  const int n = static_cast<int>(joints.size());
  const int rows = 3 * static_cast<int>(points.size());
  std::vector<mjtNum> jacp(3 * m->nv), jac(rows * n), err(rows), step(n);
  std::vector<mjtNum> jjt(rows * rows), y(rows);

  FingerIkResult result;
  for (result.iterations = 0;; ++result.iterations) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    double worst = 0;
    for (size_t p = 0; p < points.size(); ++p) {
      const mjtNum* pos = d->site_xpos + 3 * points[p].site;
      for (int a = 0; a < 3; ++a)
        err[3 * p + a] = points[p].weight * (points[p].target[a] - pos[a]);
      const double dist = mju_norm3(&err[3 * p]) / points[p].weight;
      if (p == 0) result.error = dist;
      worst = std::max(worst, dist);
    }
    if (worst < params.tolerance || result.iterations >= params.max_iterations)
      break;
    for (size_t p = 0; p < points.size(); ++p) {
      mj_jacSite(m, d, jacp.data(), nullptr, points[p].site);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < n; ++c)
          jac[(3 * p + r) * n + c] =
              points[p].weight * jacp[r * m->nv + index.joint_dof[joints[c]]];
    }
    // Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e.
    mju_mulMatMatT(jjt.data(), jac.data(), jac.data(), rows, n, rows);
    for (int r = 0; r < rows; ++r)
      jjt[r * rows + r] += params.damping * params.damping;
    mju_cholFactor(jjt.data(), rows, 0);
    mju_cholSolve(y.data(), jjt.data(), err.data(), rows);
    mju_mulMatTVec(step.data(), jac.data(), y.data(), rows, n);
    for (int c = 0; c < n; ++c) {
      const auto& spec = kHandJoints[joints[c]];
      double& q = d->qpos[index.joint_qpos[joints[c]]];
      q = std::clamp(q + std::clamp(step[c], -params.max_step, params.max_step),
                     spec.lower, spec.upper);
    }
  }
  return result;
}

FingerIkResult SolveFingerIk(const Scene& scene, mjData* data, Finger finger,
                             const std::array<double, 3>& target,
                             const FingerIkParams& params) {
  const int site = scene.index().pad_site[static_cast<int>(finger)];
  return SolveFingerIk(scene, data, finger, {IkPoint{site, target, 1.0}},
                       params);
}

}  // namespace t2m::sim
