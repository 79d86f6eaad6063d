// The DDS side that every hand node shares (hwsim, ros-adapter): joint
// commands and e-stops go through HandSafety; joint state and hand status
// go out in the bridge's protocol. The node owns what is behind it (MuJoCo
// physics, or Shadow's ROS 1 driver) and calls Update once per hand tick.
#ifndef T2M_HW_HAND_ENDPOINT_H_
#define T2M_HW_HAND_ENDPOINT_H_

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "hw/bridge_config.h"
#include "hw/dds_participant.h"
#include "hw/delay_line.h"
#include "hw/hand_safety.h"
#include "hw/messages.h"
#include "hw/reality.h"

namespace t2m::hw {

// One joint state as the hand measures it, in policy order (22 finger
// joints) plus the wrist (rh_WRJ1, rh_WRJ2), which the policy never moves.
struct HandReading {
  sim::JointValues position{}, velocity{}, effort{}, target{};
  std::array<double, 2> wrist_position{};
};

// What a hand announces in its status, so that a controller can check it
// before driving it (deploy refuses a policy trained for another hand).
struct HandIdentity {
  std::string actuation = "independent";  // or "coupled" (J0 = J1 + J2)
  double joint_loop_rate = 0;             // Hz
  std::string reality = "nominal";        // hwsim's reality; "real"
};

class HandEndpoint {
 public:
  // `node` names the node in log lines ("hwsim: rejected command ...").
  HandEndpoint(DdsParticipant& participant, const BridgeConfig& config,
               std::string node);

  // A reality's link on the command side: commands are lost with
  // link.command_drop and handled link.command_latency_ms late.
  void SetLink(const LinkParams& link, double hand_rate);
  uint64_t commands_dropped() const { return commands_dropped_; }

  void SetIdentity(const HandIdentity& identity) { identity_ = identity; }

  // Idle, holding `measured`; publishes the first status.
  void Reset(const sim::JointValues& measured);
  // Drains e-stops and commands (checked against `measured`), then ticks
  // the safety: returns the joint targets to apply now.
  const sim::JointValues& Update(const sim::JointValues& measured);
  // Publishes the joint state of this tick, then the status at 10 Hz and on
  // every mode change (logged).
  void Publish(const HandReading& reading);

  HandSafety& safety() { return safety_; }
  const HandSafety& safety() const { return safety_; }
  uint64_t state_seq() const { return state_seq_; }
  // Commands refused because another controller drives the hand.
  uint64_t rejected_other_controller() const {
    return rejected_other_controller_;
  }

 private:
  void PublishStatus();
  // One controller per hand: true if `writer` may command now. The first
  // writer owns the hand until it has been silent for the watchdog's
  // timeout (the hand holds then; a restarted deploy takes over).
  bool FromOwner(const WriterId& writer, uint64_t now_ns);

  std::string node_;
  Writer<msg::JointState, msg::JointStatePubSubType> state_writer_;
  Writer<msg::HandStatus, msg::HandStatusPubSubType> status_writer_;
  Reader<msg::JointCommand, msg::JointCommandPubSubType> commands_;
  Reader<msg::EStop, msg::EStopPubSubType> estops_;
  HandSafety safety_;
  msg::JointState state_;
  HandMode last_mode_ = HandMode::kIdle;
  uint64_t state_seq_ = 0, status_seq_ = 0;
  int64_t ticks_ = 0;
  int status_every_ = 1;  // ticks between periodic statuses
  int rejected_logged_ = 0;
  // The link: this tick's surviving commands, handled `delay` ticks later.
  DelayLine<std::vector<msg::JointCommand>> command_delay_;
  double command_drop_ = 0;
  std::mt19937_64 drop_rng_;
  uint64_t commands_dropped_ = 0;
  HandIdentity identity_;
  WriterId owner_ = WriterId::unknown();
  uint64_t owner_last_ns_ = 0;
  uint64_t owner_timeout_ns_ = 0;
  uint64_t rejected_other_controller_ = 0;
  WriterId last_refused_ = WriterId::unknown();  // logged once per writer
};

// The header every message carries: now (system clock) and a sequence number.
void FillHeader(msg::Stamp& header, uint64_t seq);

}  // namespace t2m::hw

#endif  // T2M_HW_HAND_ENDPOINT_H_
