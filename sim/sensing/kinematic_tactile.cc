#include "sim/sensing/kinematic_tactile.h"

namespace t2m::sim {

KinematicTactile::KinematicTactile(const Scene& scene, double epsilon)
    : scene_(scene), epsilon_(epsilon), data_(MakeData(scene.model())) {
  scene_.Reset(scene_.model(), data_.get());
}

void KinematicTactile::Estimate(const JointValues& q, double lid_angle,
                                TactileReadings& out) {
  const SceneIndex& index = scene_.index();
  for (int j = 0; j < kNumHandJoints; ++j)
    data_->qpos[index.joint_qpos[j]] = q[j];
  data_->qpos[index.lid_qpos] = lid_angle;
  mj_kinematics(scene_.model(), data_.get());  // site poses only, no dynamics
  ComputeTactile(scene_, scene_.model(), data_.get(), epsilon_, out);
}

}  // namespace t2m::sim
