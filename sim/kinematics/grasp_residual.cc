#include "sim/kinematics/grasp_residual.h"

#include "common/fingertip.h"

namespace t2m::sim {

FingerTarget FlatPadTarget(const Vec3& center) {
  FingerTarget target;
  target.active = true;
  target.center = center;
  target.end = center;
  target.end[2] -= common::kTipAxisDrop;
  return target;
}

std::vector<IkPoint> PadPoints(const Scene& scene, Finger finger,
                               const FingerTarget& target, double end_weight) {
  const int f = static_cast<int>(finger);
  return {{scene.index().tip_center_site[f], target.center, 1.0},
          {scene.index().tip_end_site[f], target.end, end_weight}};
}

std::vector<int> FingerJoints(Finger finger) {
  std::vector<int> joints;
  for (int i = 0; i < kNumHandJoints; ++i)
    if (kHandJoints[i].finger == finger) joints.push_back(i);
  return joints;
}

void SiteResidual(const Scene& scene, const mjData* data,
                  const std::vector<int>& joints,
                  const std::vector<IkPoint>& points, double* residual,
                  double* jacobian, mjtNum* jacp) {
  const mjModel* m = scene.model();
  const SceneIndex& index = scene.index();
  const int n = static_cast<int>(joints.size());
  for (size_t p = 0; p < points.size(); ++p) {
    const mjtNum* pos = data->site_xpos + 3 * points[p].site;
    for (int a = 0; a < 3; ++a)
      residual[3 * p + a] = points[p].weight * (pos[a] - points[p].target[a]);
    if (!jacobian) continue;
    mj_jacSite(m, data, jacp, nullptr, points[p].site);
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < n; ++c)
        jacobian[(3 * p + a) * n + c] =
            points[p].weight * jacp[a * m->nv + index.joint_dof[joints[c]]];
  }
}

}  // namespace t2m::sim
