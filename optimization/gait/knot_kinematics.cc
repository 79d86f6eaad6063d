#include "optimization/gait/knot_kinematics.h"

#include "sim/kinematics/grasp_residual.h"

#include <algorithm>
#include <array>

namespace t2m::optimization {

namespace {

// Second derivatives of a point p on a chain of hinges: with a_i the axis
// and o_i the anchor of joint i, ∂p/∂q_j = a_j × (p − o_j), and for i an
// ancestor of j (or i = j), ∂²p/∂q_i∂q_j = a_i × (a_j × (p − o_j)): joint i
// turns a_j, o_j and p alike. MuJoCo numbers joints in tree order, so on
// one finger the lower id is the ancestor.
void TipHessianAt(const mjModel* m, const mjData* d,
                  const sim::SceneIndex& index, const std::vector<int>& joints,
                  const double* p, double* hess) {
  constexpr int kJ = KnotKinematics::kMaxFingerJoints;
  const int n = static_cast<int>(joints.size());
  std::fill(hess, hess + KnotKinematics::kHessianSize, 0.0);
  std::array<int, kJ> id{};
  for (int c = 0; c < n; ++c) id[c] = m->dof_jntid[index.joint_dof[joints[c]]];
  for (int c1 = 0; c1 < n; ++c1)
    for (int c2 = 0; c2 < n; ++c2) {
      const int outer = id[c1] <= id[c2] ? id[c1] : id[c2];
      const int inner = id[c1] <= id[c2] ? id[c2] : id[c1];
      const double* a_outer = d->xaxis + 3 * outer;
      const double* a_inner = d->xaxis + 3 * inner;
      double w[3], v[3], h[3];
      mju_sub3(w, p, d->xanchor + 3 * inner);
      mju_cross(v, a_inner, w);
      mju_cross(h, a_outer, v);
      for (int a = 0; a < 3; ++a) hess[(a * kJ + c1) * kJ + c2] = h[a];
    }
}

}  // namespace

KnotKinematics::KnotKinematics(const sim::Scene& scene, int knots)
    : scene_(scene),
      data_(sim::MakeData(scene.model())),
      tip_pos_(knots * sim::kNumFingers * 3),
      tip_jac_(knots * sim::kNumFingers * 3 * kMaxFingerJoints),
      tip_hess_(knots * sim::kNumFingers * kHessianSize) {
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
      TipHessianAt(m, data_.get(), index, finger_joints_[f],
                   data_->site_xpos + 3 * site,
                   &tip_hess_[(k * sim::kNumFingers + f) * kHessianSize]);
    }
  }
}

}  // namespace t2m::optimization
