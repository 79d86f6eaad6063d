// Couples the soft-finger patch model (model/) to the MuJoCo scene: each
// physics step, every finger's penetration (from its taxels: depth =
// depth_per_cd · max_j cd_ij) and its pad's slip along the rim and spin
// about the contact normal relative to the lid go into the model, which
// integrates across the step and returns the virtual torque for the lid
// hinge. MuJoCo still resolves the point contacts; this adds the patch.
#ifndef T2M_SIM_VIRTUAL_TORQUE_H_
#define T2M_SIM_VIRTUAL_TORQUE_H_

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "model/soft_finger_model.h"
#include "sim/tactile.h"

namespace t2m::sim {

class Scene;

struct VirtualTorqueParams {
  bool enabled = false;
  double depth_per_cd = 0.001;  // m of pad compression at cd = 1
  double max_torque = 0.5;      // N·m, safety clamp on the hinge torque
  model::SoftFingerParams model;
};

class VirtualTorque {
 public:
  VirtualTorque(const Scene& scene, const VirtualTorqueParams& params);
  void Reset();
  // Reads pad poses and velocities from `data` (kinematics and cvel
  // current), integrates over dt, returns the hinge torque (N·m).
  double Compute(const mjModel* model, const mjData* data,
                 const TactileReadings& tactile, double dt);
  const model::SoftFingerModel& soft_finger() const { return model_; }

 private:
  const Scene& scene_;
  VirtualTorqueParams params_;
  model::SoftFingerModel model_;
  std::vector<model::FingerContactInput> inputs_;
  std::array<double, kNumFingers> previous_depth_{};
};

}  // namespace t2m::sim

#endif  // T2M_SIM_VIRTUAL_TORQUE_H_
