// The policy's action space, one value per actuator the hand has. An
// independent hand (hand.actuation independent) has 22, one per joint. The
// real Shadow Hand (coupled) drives J1 and J2 of FF, MF, RF and LF with one
// J0 tendon motor, so a policy for it has 18: a coupled finger's J0 action
// sits in its J2 slot and its J1 slot is gone. The env, the action filter
// and every controller keep working on 22 joint actions; this maps between
// the two at the policy's edge (training batches, demos, PolicyController).
#ifndef T2M_SIM_TASK_ACTION_SPACE_H_
#define T2M_SIM_TASK_ACTION_SPACE_H_

#include <vector>

#include "sim/scene/scene_params.h"
#include "sim/scene/shadow_hand_spec.h"

namespace t2m::sim {

inline constexpr int kNumCoupledActions = 18;

class ActionSpace {
 public:
  explicit ActionSpace(HandActuation actuation);

  int dim() const { return static_cast<int>(joint_.size()); }
  HandActuation actuation() const { return actuation_; }
  // Joint index of policy action i (a coupled finger's J0: its J2).
  int joint(int i) const { return joint_[i]; }

  // policy [dim] → joint action [22]. A coupled finger's J1 and J2 both get
  // its J0 action: the J0 target (J1 + J2) moves by twice the action scale,
  // as J0's range is twice each joint's.
  template <typename T>
  void Expand(const T* policy, double* joint) const {
    for (int i = 0; i < dim(); ++i) {
      joint[joint_[i]] = static_cast<double>(policy[i]);
      if (partner_[i] >= 0) joint[partner_[i]] = static_cast<double>(policy[i]);
    }
  }
  // joint action [22] → policy [dim]. A coupled finger's J0 action is the
  // mean of its J1 and J2 actions: the J0 target then moves by the sum of
  // their increments, what the 22 actions ask of the tendon.
  template <typename T>
  void Reduce(const double* joint, T* policy) const {
    for (int i = 0; i < dim(); ++i)
      policy[i] = static_cast<T>(
          partner_[i] >= 0 ? 0.5 * (joint[joint_[i]] + joint[partner_[i]])
                           : joint[joint_[i]]);
  }

 private:
  HandActuation actuation_;
  std::vector<int> joint_;    // policy index → joint index
  std::vector<int> partner_;  // policy index → the J1 it also drives, or -1
};

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_ACTION_SPACE_H_
