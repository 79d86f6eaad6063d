// LidEnv::SetMeasuredState: the env put in a state a controller measured,
// for model-predictive planners that roll the env itself forward.
#include <algorithm>

#include "sim/task/lid_env.h"

namespace t2m::sim {

void LidEnv::SetMeasuredState(const MeasuredState& state) {
  const mjModel* m = model_.get();
  mjData* d = plant_.data();
  const SceneIndex& index = scene_.index();
  ApplyLidParams();
  scene_.Reset(m, d);  // contacts, forces and the lid's torque at rest
  plant_.Reset(state.command);
  for (int i = 0; i < kNumHandJoints; ++i) {
    const auto& spec = kHandJoints[i];
    d->qpos[index.joint_qpos[i]] =
        std::clamp(state.joint_position[i], spec.lower, spec.upper);
    d->qvel[index.joint_dof[i]] = state.joint_velocity[i];
  }
  d->qpos[index.lid_qpos] = state.lid_angle;
  d->qvel[index.lid_dof] = state.lid_velocity;
  actions_.Reset(state.target);  // no previous action
  actions_.filter().Restore(state.target, state.smoothed_action);
  scene_.WriteTargets(state.command, d);
  mj_forward(m, d);
  joint_delta_.fill(0);
  torque_.fill(0);
  for (int i = 0; i < kNumHandJoints; ++i)
    joint_vel_[i] = state.joint_velocity[i];
  have_frame_ = false;
  metrics_ = {};
  MeasurePadForces();
  Sense();
  tip_previous_ = tip_position_;
  tip_velocity_ = {};
  was_in_contact_ = tactile_.in_contact;
}

MeasuredState LidEnv::CurrentState() const {
  const mjData* d = plant_.data();
  const SceneIndex& index = scene_.index();
  MeasuredState state;
  for (int i = 0; i < kNumHandJoints; ++i) {
    state.joint_position[i] = d->qpos[index.joint_qpos[i]];
    state.joint_velocity[i] = d->qvel[index.joint_dof[i]];
  }
  state.target = actions_.filter().targets();
  state.smoothed_action = actions_.filter().smoothed();
  state.command = plant_.command();
  state.lid_angle = scene_.LidAngle(d);
  state.lid_velocity = scene_.LidVelocity(d);
  return state;
}

}  // namespace t2m::sim
