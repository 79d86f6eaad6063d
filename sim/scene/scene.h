// A compiled lid-twisting scene: the immutable mjModel plus the indices that
// the env, tactile sensing and controllers use to find joints, actuators,
// taxels and guides. Thread-safe to share; each worker makes its own mjData.
#ifndef T2M_SIM_SCENE_SCENE_H_
#define T2M_SIM_SCENE_SCENE_H_

#include <array>
#include <string>
#include <vector>

#include "sim/scene/lid_profile.h"
#include "sim/scene/mujoco_handles.h"
#include "sim/scene/scene_params.h"
#include "sim/scene/shadow_hand_spec.h"

namespace t2m::sim {

struct SceneIndex {
  std::array<int, kNumHandJoints> joint_qpos{};  // qpos address per hand joint
  std::array<int, kNumHandJoints> joint_dof{};   // dof address per hand joint
  // Actuator id per hand joint; -1 for a coupled hand's J1 and J2.
  std::array<int, kNumHandJoints> actuator{};
  // The coupled hand's J0 actuators (FF, MF, RF, LF) and the policy-order
  // indices of their J1 and J2; empty for the independent hand.
  struct CoupledFinger {
    int actuator = -1, j1 = -1, j2 = -1;
  };
  std::vector<CoupledFinger> coupled;
  int lid_body = -1, lid_joint = -1, lid_qpos = -1, lid_dof = -1;
  int lid_geom = -1;
  std::array<int, kNumFingers> pad_site{};  // fingertip pad site per finger
  std::array<int, kNumFingers> tip_center_site{};  // on the pad's capsule axis
  std::array<int, kNumFingers> tip_end_site{};     // capsule axis near the tip
  std::array<int, kNumFingers> tip_body{};         // distal body per finger
  std::array<int, kNumFingers> tip_geom{};  // distal collision geom per finger
  // taxel_site[f * k + j]: taxel j of finger f.
  std::vector<int> taxel_site;
  std::vector<int> guide_site;
  std::vector<int> hand_bodies;  // every moving body of the hand
};

class Scene {
 public:
  explicit Scene(const SceneParams& params);

  const mjModel* model() const { return model_.get(); }
  const SceneParams& params() const { return params_; }
  const SceneIndex& index() const { return index_; }
  const LidProfile& profile() const { return profile_; }
  const std::string& xml() const { return xml_; }
  int taxels_per_finger() const { return params_.taxels_per_finger; }

  // mj_resetData, then the hand's gravity compensation, then mj_forward.
  void Reset(const mjModel* model, mjData* data) const;
  // Cancels gravity on every hand body with a constant upward force at its
  // centre of mass (xfrc_applied), as the real hand's position controller
  // does. Lasts until xfrc_applied is cleared (mj_resetData clears it).
  void ApplyGravityCompensation(const mjModel* model, mjData* data) const;

  // Joint targets (policy order) into the position actuators' ctrl: one per
  // joint, or for a coupled finger J0 = J1 + J2.
  void WriteTargets(const JointValues& targets, mjData* data) const;
  // The actuators' torque on hand joint j (N·m), either actuation.
  double JointTorque(const mjData* data, int j) const;

  // Lid angle about +z (rad) and its rate (rad/s).
  double LidAngle(const mjData* data) const;
  double LidVelocity(const mjData* data) const;
  // lid.max_speed: clamps the hinge's speed to the limit and takes back the
  // angle the excess speed added in the last (Euler) integration; call after
  // each integration, before the next step's kinematics. True when it
  // clamped.
  bool LimitLidSpeed(mjData* data) const;

 private:
  void BuildIndex();

  SceneParams params_;
  std::string xml_;
  ModelPtr model_;
  SceneIndex index_;
  LidProfile profile_;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_SCENE_SCENE_H_
