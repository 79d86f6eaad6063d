// What a hand driver must enforce whatever the controller sends, kept free
// of DDS so that it is tested directly: command validation (names, sizes,
// NaN/inf, stale or out-of-order sequence numbers), joint-limit clamping, a
// per-tick step limit, the watchdog (no fresh command for 250 ms → hold
// position) and the e-stop (freeze; refuse commands until an explicit
// reset). Every rejection is counted.
#ifndef T2M_HW_HAND_SAFETY_H_
#define T2M_HW_HAND_SAFETY_H_

#include <cstdint>
#include <string>
#include <vector>

#include "hw/joint_map.h"

namespace t2m::hw {

enum class HandMode { kIdle, kRunning, kHolding, kEStopped };
const char* HandModeName(HandMode mode);

struct SafetyParams {
  double watchdog_timeout = 0.25;  // s without an accepted command → hold
  double stale_after = 0.25;       // s, commands older (or newer) are stale
  double max_step = 0.1;           // rad per control tick (6 rad/s at 60 Hz)
  // rad: a target at most this far outside its joint's range is clamped to
  // the limit; one farther out is a bad command and the whole command is
  // rejected (a 10 rad target is a bug, not a wish to reach the limit).
  double limit_margin = 0.05;
};

struct SafetyCounters {
  uint64_t accepted = 0;
  uint64_t rejected_malformed = 0;  // sizes, names, unknown mode
  uint64_t rejected_non_finite = 0;
  uint64_t rejected_stale = 0;
  uint64_t rejected_out_of_order = 0;
  uint64_t rejected_estopped = 0;
  uint64_t rejected_out_of_range = 0;  // beyond a limit by more than the margin
  uint64_t clamped = 0;
  uint64_t rate_limited = 0;
  uint64_t watchdog_trips = 0;
  uint64_t rejected() const {
    return rejected_malformed + rejected_non_finite + rejected_stale +
           rejected_out_of_order + rejected_estopped + rejected_out_of_range;
  }
};

struct CommandInput {
  uint64_t stamp_ns = 0;
  uint64_t seq = 0;
  bool hold = false;  // COMMAND_HOLD: keep the current position
  // The message's mode is one this hand knows (POSITION or HOLD); a foreign
  // sender may put any number there, and an unknown one is malformed.
  bool known_mode = true;
  int mode_value = 0;  // as received, for the rejection reason
  std::vector<std::string> names;
  std::vector<double> positions;
};

class HandSafety {
 public:
  explicit HandSafety(const SafetyParams& params = {});

  // Starts idle, holding `measured` (the joint positions now).
  void Reset(const sim::JointValues& measured);
  // Returns true if accepted; otherwise `why` says which check failed.
  bool HandleCommand(const CommandInput& command, uint64_t now_ns,
                     const sim::JointValues& measured,
                     std::string* why = nullptr);
  // engaged: freeze (keep the current targets) and refuse commands;
  // !engaged: reset to idle (still holding) until the next valid command.
  void HandleEStop(bool engaged);
  // The hand itself failed (e.g. a physics reset): e-stop holding `at`.
  void Fault(const sim::JointValues& at);
  // Once per control tick: watchdog, then the target to apply, moved at
  // most max_step from the previous one.
  const sim::JointValues& Tick(uint64_t now_ns);

  HandMode mode() const { return mode_; }
  const SafetyCounters& counters() const { return counters_; }
  const sim::JointValues& applied() const { return applied_; }
  // The newest command applied (0: none yet); kept across holds, which
  // only restart the ordering check for a new commander.
  uint64_t last_applied_seq() const { return last_applied_seq_; }

 private:
  void Hold();

  SafetyParams params_;
  HandMode mode_ = HandMode::kIdle;
  SafetyCounters counters_;
  sim::JointValues desired_{}, applied_{};
  uint64_t last_seq_ = 0;  // newest accepted seq in this session
  uint64_t last_applied_seq_ = 0;
  uint64_t last_accept_ns_ = 0;  // receive time of that command
};

}  // namespace t2m::hw

#endif  // T2M_HW_HAND_SAFETY_H_
