// `tac2motion hwsim`: a simulated Shadow Hand that speaks the real hand's
// protocol. The MuJoCo scene with the lid runs a joint control loop at
// hand.rate with EMA-smoothed targets behind HandSafety, publishes joint
// state, tactile and (simulation only) the lid's angle every tick, and the
// hand status at 10 Hz and on every mode change.
#ifndef T2M_HW_SIM_HAND_NODE_H_
#define T2M_HW_SIM_HAND_NODE_H_

#include <atomic>
#include <string>

#include "hw/bridge_config.h"
#include "hw/hand_safety.h"
#include "hw/loop_timer.h"
#include "sim/task/env_params.h"

namespace t2m::hw {

struct SimHandOptions {
  double duration = 0;   // s, 0 = until stopped
  double lid_angle = 0;  // rad, initial
  // Latency benchmark: answer every command at once with a joint state
  // echoing its seq (no physics), instead of the control loop.
  bool echo = false;
};

struct SimHandSummary {
  LoopStats loop;  // the hand loop (echo mode: ticks = commands answered)
  SafetyCounters counters;
  HandMode final_mode = HandMode::kIdle;
  double lid_rotation = 0;  // rad, final minus initial lid angle
  int physics_resets = 0;
  std::string Describe() const;
};

SimHandSummary RunSimHand(const BridgeConfig& config, const sim::EnvParams& env,
                          const SimHandOptions& options,
                          const std::atomic<bool>& stop);

}  // namespace t2m::hw

#endif  // T2M_HW_SIM_HAND_NODE_H_
