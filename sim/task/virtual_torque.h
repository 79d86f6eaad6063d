// Couples the soft-finger patch model (model/) to the MuJoCo scene: each
// physics step, every finger's normal load and its pad's slip along the rim
// and spin about the contact normal relative to the lid go into the model,
// which integrates across the step and returns the virtual torque for the
// lid hinge. MuJoCo still resolves the point contacts; this adds the patch.
//
// The load is MuJoCo's own: the normal force of the finger's distal geom on
// the lid (mj_contactForce, summed over its contacts), turned into the
// Hertz penetration that carries it, δ = (F_n/k)^{2/3}, so the patch's F_n
// equals the force the pad really presses with and grows with squeeze, as a
// soft finger's does. (The taxels only measure closeness to the guides.)
#ifndef T2M_SIM_TASK_VIRTUAL_TORQUE_H_
#define T2M_SIM_TASK_VIRTUAL_TORQUE_H_

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "model/soft_finger_model.h"
#include "sim/scene/shadow_hand_spec.h"

namespace t2m::sim {

class Scene;

// auto: on for the Tac2Motion variants (tac2motion, cpr_rr, crr_rr), which
// the paper trains with it, off for the baseline, which has no such term.
enum class VirtualTorqueMode { kAuto, kOn, kOff };

struct VirtualTorqueParams {
  VirtualTorqueMode mode = VirtualTorqueMode::kAuto;
  double max_torque = 0.5;  // N·m, safety clamp on the hinge torque
  model::SoftFingerParams model;
};

class VirtualTorque {
 public:
  VirtualTorque(const Scene& scene, const VirtualTorqueParams& params);
  void Reset();
  // Reads each finger's normal force on the lid; call right after
  // mj_step2, while d->contact and efc_force belong to the same solve.
  void MeasureNormalForces(const mjModel* model, const mjData* data);
  // Reads pad poses and velocities from `data` (kinematics and cvel
  // current), integrates over dt, returns the hinge torque (N·m): the
  // patches' torque, limited so that it cannot drive the lid past the
  // loaded pads' speed within the step (explicit coupling stays stable).
  double Compute(const mjModel* model, const mjData* data, double dt);
  const model::SoftFingerModel& soft_finger() const { return model_; }
  // The soft-finger inputs of the last Compute (to replay a grasp).
  const std::vector<model::FingerContactInput>& inputs() const {
    return inputs_;
  }
  // N·m, the patches' torque on the lid before the stability limit.
  double patch_torque() const { return patch_torque_; }
  // N, per finger, from the last MeasureNormalForces.
  const std::array<double, kNumFingers>& normal_force() const {
    return normal_force_;
  }

 private:
  const Scene& scene_;
  VirtualTorqueParams params_;
  model::SoftFingerModel model_;
  std::vector<model::FingerContactInput> inputs_;
  std::array<double, kNumFingers> normal_force_{};
  double hertz_stiffness_ = 0;  // k, N/m^{3/2}
  double patch_torque_ = 0;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_VIRTUAL_TORQUE_H_
