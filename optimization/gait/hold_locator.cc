#include "optimization/gait/hold_locator.h"

#include <algorithm>
#include <cmath>

#include "common/fingertip.h"
#include "optimization/gait/rim_geometry.h"

namespace t2m::optimization {
namespace {
constexpr int kIterations = 6;    // Gauss-Newton steps along the rim
constexpr double kMaxStep = 0.3;  // rad per step: stay on the nearby face
}  // namespace

HoldLocator::HoldLocator(const sim::Scene& scene, const GaitNlpParams& params)
    : scene_(scene),
      data_(sim::MakeData(scene.model())),
      offset_(common::kFingertipRadius + params.squeeze) {
  scene_.Reset(scene_.model(), data_.get());
}

double HoldLocator::Psi(const sim::JointValues& q, double lid_angle,
                        int finger) {
  const sim::SceneIndex& index = scene_.index();
  for (int j = 0; j < sim::kNumHandJoints; ++j)
    data_->qpos[index.joint_qpos[j]] = q[j];
  mj_kinematics(scene_.model(), data_.get());
  const double* p = data_->site_xpos + 3 * index.tip_center_site[finger];
  // The lid's axis is the world z axis (as in the hold constraint).
  const Vec2 v = Rotate(-lid_angle, {p[0], p[1]});
  double psi = std::atan2(v[1], v[0]);
  for (int i = 0; i < kIterations; ++i) {
    const RimContact c = RimContactAt(scene_.profile(), psi, offset_);
    const double r0 = c.point[0] - v[0], r1 = c.point[1] - v[1];
    const double dd = c.dpoint[0] * c.dpoint[0] + c.dpoint[1] * c.dpoint[1];
    if (dd < 1e-12) break;
    const double step = -(r0 * c.dpoint[0] + r1 * c.dpoint[1]) / dd;
    psi += std::clamp(step, -kMaxStep, kMaxStep);
    if (std::abs(step) < 1e-9) break;
  }
  return psi;
}

}  // namespace t2m::optimization
