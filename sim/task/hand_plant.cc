#include "sim/task/hand_plant.h"

#include <cmath>

#include "sim/sensing/fingertip_pressure.h"

namespace t2m::sim {

HandPlant::HandPlant(const Scene& scene, const EnvParams& params,
                     const mjModel* model, double joint_ema)
    : scene_(scene),
      model_(model),
      data_(MakeData(model)),
      loop_(joint_ema, params.control.joint_speed_limit,
            params.control.substeps * model->opt.timestep),
      substeps_(params.control.substeps) {
  if (params.VirtualTorqueEnabled())
    virtual_torque_ =
        std::make_unique<VirtualTorque>(scene, params.virtual_torque);
}

void HandPlant::Reset(const JointValues& command) {
  loop_.Reset(command);
  if (virtual_torque_) virtual_torque_->Reset();
  data_->qfrc_applied[scene_.index().lid_dof] = 0;
  pad_force_.fill(0);
  ClearTorqueSum();
}

void HandPlant::Tick(const JointValues& target, bool measure_pads) {
  scene_.WriteTargets(loop_.Tick(target), data_.get());
  RunPhysics(measure_pads);
}

void HandPlant::Hold(bool measure_pads) {
  scene_.WriteTargets(loop_.command(), data_.get());
  RunPhysics(measure_pads);
}

void HandPlant::RunPhysics(bool measure_pads) {
  const mjModel* m = model_;
  mjData* d = data_.get();
  const int lid_dof = scene_.index().lid_dof;
  for (int s = 0; s < substeps_; ++s) {
    mj_step2(m, d);
    scene_.LimitLidSpeed(d);
    if (virtual_torque_) virtual_torque_->MeasureNormalForces(m, d);
    // The pads' forces of the tick's last step (after step1 the contacts
    // are the next step's).
    if (measure_pads && s == substeps_ - 1)
      FingertipNormalForces(scene_, m, d, pad_force_);
    mj_step1(m, d);
    if (virtual_torque_) {
      // Held over the next physics step.
      const double torque = virtual_torque_->Compute(m, d, m->opt.timestep);
      d->qfrc_applied[lid_dof] = torque;
      torque_sum_ += torque;
    }
    ++steps_;
  }
}

const char* HandPlant::PhysicsFailure() const {
  const mjData* d = data_.get();
  constexpr const char* kUnstable = "NaN or unstable state";
  if (d->warning[mjWARN_BADQACC].number > 0 ||
      d->warning[mjWARN_BADQPOS].number > 0 ||
      d->warning[mjWARN_BADQVEL].number > 0)
    return kUnstable;
  if (d->warning[mjWARN_CONTACTFULL].number > 0)
    return "contact buffer full (scene.max_contacts)";
  if (d->warning[mjWARN_CNSTRFULL].number > 0)
    return "constraint buffer full (scene.max_constraint_rows)";
  for (int i = 0; i < model_->nv; ++i)
    if (!std::isfinite(d->qvel[i]) || std::abs(d->qvel[i]) > 1e3)
      return kUnstable;
  for (int i = 0; i < model_->nq; ++i)
    if (!std::isfinite(d->qpos[i])) return kUnstable;
  return nullptr;
}

}  // namespace t2m::sim
