// The hand's joint loop between two policy steps: every tick (60 Hz on the
// real hand and in hwsim) its command moves toward the held target by an
// EMA, command = ema·target + (1 − ema)·command. One class for the env
// (control.joint_ema, with control.policy_rate) and hwsim (hand.ema), so a
// target sequence becomes the same joint commands in both.
#ifndef T2M_SIM_TASK_JOINT_TARGET_LOOP_H_
#define T2M_SIM_TASK_JOINT_TARGET_LOOP_H_

#include "sim/scene/shadow_hand_spec.h"

namespace t2m::sim {

class JointTargetLoop {
 public:
  // ema in (0, 1]; 1 passes the target through unchanged.
  explicit JointTargetLoop(double ema);

  void Reset(const JointValues& command) { command_ = command; }
  // One tick toward `target`; returns the command to send.
  const JointValues& Tick(const JointValues& target);
  const JointValues& command() const { return command_; }
  double ema() const { return ema_; }

 private:
  double ema_;
  JointValues command_{};
};

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_JOINT_TARGET_LOOP_H_
