#include "optimization/gait_constraint.h"
#include "sim/kinematics/grasp_residual.h"

#include <algorithm>

namespace t2m::optimization {

double GaitContext::HoldStartAngle(const double* x, int k, int f) const {
  const int start = schedule->hold_start[k][f];
  return x[layout.ThetaIndex(start)] -
         (schedule->hold_wraps[k][f] ? x[layout.DeltaIndex()] : 0);
}

KnotKinematics::KnotKinematics(const sim::Scene& scene, int knots)
    : scene_(scene),
      data_(sim::MakeData(scene.model())),
      tip_pos_(knots * sim::kNumFingers * 3),
      tip_jac_(knots * sim::kNumFingers * 3 * kMaxFingerJoints) {
  for (int f = 0; f < sim::kNumFingers; ++f)
    finger_joints_[f] = sim::FingerJoints(static_cast<sim::Finger>(f));
}

void KnotKinematics::Update(const GaitLayout& layout, const double* x) {
  const int n = layout.num_variables();
  if (!cached_x_.empty() && std::equal(x, x + n, cached_x_.begin())) return;
  cached_x_.assign(x, x + n);
  const mjModel* m = scene_.model();
  const sim::SceneIndex& index = scene_.index();
  std::vector<mjtNum> jacp(3 * m->nv);
  for (int k = 0; k < layout.knots; ++k) {
    for (int j = 0; j < sim::kNumHandJoints; ++j)
      data_->qpos[index.joint_qpos[j]] = x[layout.QIndex(k, j)];
    mj_kinematics(m, data_.get());
    mj_comPos(m, data_.get());
    for (int f = 0; f < sim::kNumFingers; ++f) {
      const int site = index.tip_center_site[f];
      mju_copy3(&tip_pos_[(k * sim::kNumFingers + f) * 3],
                data_->site_xpos + 3 * site);
      mj_jacSite(m, data_.get(), jacp.data(), nullptr, site);
      double* jac =
          &tip_jac_[(k * sim::kNumFingers + f) * 3 * kMaxFingerJoints];
      for (int a = 0; a < 3; ++a)
        for (size_t c = 0; c < finger_joints_[f].size(); ++c)
          jac[a * kMaxFingerJoints + c] =
              jacp[a * m->nv + index.joint_dof[finger_joints_[f][c]]];
    }
  }
}

}  // namespace t2m::optimization
