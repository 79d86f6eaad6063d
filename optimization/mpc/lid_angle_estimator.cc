#include "optimization/mpc/lid_angle_estimator.h"

#include <cmath>

#include "common/math_constants.h"

namespace t2m::optimization {

LidAngleEstimator::LidAngleEstimator(const sim::Scene& scene)
    : scene_(scene), data_(sim::MakeData(scene.model())) {
  scene_.Reset(scene_.model(), data_.get());
  mj_kinematics(scene_.model(), data_.get());
  const double* lid = data_->xpos + 3 * scene_.index().lid_body;
  center_[0] = lid[0];
  center_[1] = lid[1];
}

void LidAngleEstimator::PadAngles(const sim::JointValues& q,
                                  std::array<double, sim::kNumFingers>& out) {
  const sim::SceneIndex& index = scene_.index();
  for (int j = 0; j < sim::kNumHandJoints; ++j)
    data_->qpos[index.joint_qpos[j]] = q[j];
  mj_kinematics(scene_.model(), data_.get());
  for (int f = 0; f < sim::kNumFingers; ++f) {
    const double* p = data_->site_xpos + 3 * index.pad_site[f];
    out[f] = std::atan2(p[1] - center_[1], p[0] - center_[0]);
  }
}

void LidAngleEstimator::Reset(double angle, const sim::JointValues& q) {
  angle_ = angle;
  PadAngles(q, last_);
}

double LidAngleEstimator::Update(
    const sim::JointValues& q,
    const std::array<bool, sim::kNumFingers>& holding) {
  std::array<double, sim::kNumFingers> now{};
  PadAngles(q, now);
  double sum = 0;
  int count = 0;
  for (int f = 0; f < sim::kNumFingers; ++f) {
    if (!holding[f]) continue;
    // Wrapped to (−π, π]: a pad never moves half a turn in one update.
    sum += std::remainder(now[f] - last_[f], 2 * common::kPi);
    ++count;
  }
  if (count > 0) angle_ += sum / count;
  last_ = now;
  return angle_;
}

}  // namespace t2m::optimization
