// The hand and the lid as a plant, the one piece of code between a joint
// target and the physics: every joint-loop tick (1 / (scene.timestep ×
// control.substeps), 60 Hz) the joint loop's command moves toward the held
// target (control.joint_ema), then `substeps` MuJoCo steps run with the
// lid's speed cap and the soft finger's virtual torque on the lid hinge.
// LidEnv steps a policy step as TicksPerPolicyStep() ticks; hwsim steps one
// tick per hand-loop period. So hwsim is the env's physics, not a copy.
//
// mj_step is split as step2 (actuation, constraints, integration of the
// state whose step1 quantities are current) then step1 (positions and
// velocities of the new state): the same as mj_step for Euler, and it
// leaves the kinematics current for sensing without an extra mj_kinematics.
#ifndef T2M_SIM_TASK_HAND_PLANT_H_
#define T2M_SIM_TASK_HAND_PLANT_H_

#include <mujoco/mujoco.h>

#include <array>
#include <memory>

#include "sim/scene/mujoco_handles.h"
#include "sim/scene/scene.h"
#include "sim/task/env_params.h"
#include "sim/task/joint_target_loop.h"
#include "sim/task/virtual_torque.h"

namespace t2m::sim {

class HandPlant {
 public:
  // `model` (the scene's model or a workspace copy of it) must outlive the
  // plant; `joint_ema` is the joint loop's (control.joint_ema in the env).
  HandPlant(const Scene& scene, const EnvParams& params, const mjModel* model,
            double joint_ema);

  // New episode: the joint loop's command at `command`, the soft finger at
  // rest, no torque applied. The caller has put data() in its start state.
  void Reset(const JointValues& command);
  // One joint-loop tick toward `target`. `measure_pads`: read the pads'
  // contact normal forces of the tick's last physics step (pad_force()).
  void Tick(const JointValues& target, bool measure_pads);
  // One tick with the command held where it is (a hand that holds).
  void Hold(bool measure_pads);
  // Puts the joint loop's command where a planner measured it.
  void RestoreCommand(const JointValues& command) { loop_.Reset(command); }

  // Null while the state is sound, else what broke (NaN, instability, a
  // full contact or constraint buffer, which drops contacts silently).
  const char* PhysicsFailure() const;

  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const JointValues& command() const { return loop_.command(); }
  const JointTargetLoop& joint_loop() const { return loop_; }
  // N·m, the virtual torque's mean over the ticks since ClearTorqueSum().
  double mean_virtual_torque() const {
    return steps_ > 0 ? torque_sum_ / steps_ : 0.0;
  }
  void ClearTorqueSum() { torque_sum_ = 0, steps_ = 0; }
  // Per fingertip, the pad's contact normal force (N), when measured.
  const std::array<double, kNumFingers>& pad_force() const {
    return pad_force_;
  }
  const VirtualTorque* virtual_torque() const { return virtual_torque_.get(); }
  int substeps() const { return substeps_; }
  // s per tick: scene.timestep × control.substeps.
  double tick_seconds() const { return substeps_ * model_->opt.timestep; }

 private:
  void RunPhysics(bool measure_pads);

  const Scene& scene_;
  const mjModel* model_;
  DataPtr data_;
  JointTargetLoop loop_;
  int substeps_;
  std::unique_ptr<VirtualTorque> virtual_torque_;  // null when disabled
  std::array<double, kNumFingers> pad_force_{};
  double torque_sum_ = 0;
  int steps_ = 0;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_HAND_PLANT_H_
