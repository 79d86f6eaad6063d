// `tac2motion hwsim`: a simulated Shadow Hand that speaks the real hand's
// protocol. The MuJoCo scene with the lid runs a joint control loop at
// hand.rate with EMA-smoothed targets behind HandSafety, publishes joint
// state, tactile and (simulation only) the lid's angle every tick, and the
// hand status at 10 Hz and on every mode change.
#ifndef T2M_HW_SIM_HAND_NODE_H_
#define T2M_HW_SIM_HAND_NODE_H_

#include <atomic>
#include <cstdint>
#include <string>

#include "hw/bridge_config.h"
#include "hw/hand_safety.h"
#include "hw/loop_timer.h"
#include "hw/reality.h"
#include "sim/task/env_params.h"

namespace t2m::hw {

struct SimHandOptions {
  double duration = 0;   // s, 0 = until stopped
  double lid_angle = 0;  // rad, initial
  // Latency benchmark: answer every command at once with a joint state
  // echoing its seq (no physics), instead of the control loop.
  bool echo = false;
  // The joint loop's EMA per tick; < 0 = hand.ema. hwsim --policy sets the
  // policy's control.joint_ema, so the nominal hand is the trained one.
  double joint_ema = -1;
  // The reality's link (latency, state rate, drops); ideal by default.
  LinkParams link;
  // A `randomize: true` reality: this run's physics is one draw of the env's
  // training randomization from `physics_seed`; false = the nominal scene.
  bool randomize_physics = false;
  uint64_t physics_seed = 1;
  // rad, Gaussian noise on every published joint position (a reality's
  // sensor_noise: the env's joint_noise_std), drawn from physics_seed.
  double joint_noise_std = 0;
  // The reality's name, announced in the hand's status.
  std::string reality = "nominal";
};

struct SimHandSummary {
  LoopStats loop;  // the hand loop (echo mode: ticks = commands answered)
  SafetyCounters counters;
  HandMode final_mode = HandMode::kIdle;
  double lid_rotation = 0;  // rad, final minus initial lid angle
  // The truth, not what the (maybe delayed) lid topic said, counted from
  // the first tick in running mode: time spent running, the lid's rotation
  // during it, the first revolution (+2π; -1 if none) and when the hand last
  // left running (-1 if it never did; a deploy that ends trips the watchdog).
  double running_seconds = 0;
  double running_rotation = 0;  // rad
  double first_revolution_s = -1;
  double left_running_s = -1;
  int physics_resets = 0;
  uint64_t commands_dropped = 0;  // by the reality's link
  // Ticks whose DDS writes took longer than a tick (the loop, and with it
  // the watchdog, waited), and the longest such wait.
  int publish_stalls = 0;
  double longest_publish_stall_s = 0;
  std::string physics = "nominal";  // or the training physics drawn
  double joint_noise_std = 0;       // rad, on the published positions
  std::string Describe() const;
};

SimHandSummary RunSimHand(const BridgeConfig& config, const sim::EnvParams& env,
                          const SimHandOptions& options,
                          const std::atomic<bool>& stop);

}  // namespace t2m::hw

#endif  // T2M_HW_SIM_HAND_NODE_H_
