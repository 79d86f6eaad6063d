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
  // And the real hand's joint speed limits (Shadow's URDF, HandJointSpec::
  // max_velocity: 2 rad/s on the fingers' J1-J4, LFJ5 and THJ2, 4 on THJ5,
  // THJ4, THJ3, THJ1): per tick of `tick_seconds` the command moves at most
  // max_velocity × tick_seconds, so a target the hand cannot follow is
  // reached later, not skipped, and the action keeps its authority.
  JointTargetLoop(double ema, bool speed_limited, double tick_seconds);

  void Reset(const JointValues& command) {
    command_ = command;
    limited_ticks_ = 0;
  }
  // One tick toward `target`; returns the command to send.
  const JointValues& Tick(const JointValues& target);
  const JointValues& command() const { return command_; }
  double ema() const { return ema_; }
  bool speed_limited() const { return speed_limited_; }
  // Ticks in which the limit held some joint back (since the last Reset).
  long limited_ticks() const { return limited_ticks_; }

 private:
  double ema_;
  bool speed_limited_ = false;
  JointValues max_step_{};  // rad per tick, when speed limited
  long limited_ticks_ = 0;
  JointValues command_{};
};

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_JOINT_TARGET_LOOP_H_
