// `tac2motion deploy`: runs any sim::Controller against a hand over DDS,
// exactly as in training: it builds the actor observation with the env's
// own code (sim::WriteActorObservation, the same tactile encoder, the same
// sim::ActionFilter) from the hand's joint state and tactile messages, runs
// the controller at deploy.rate, publishes joint targets by name, logs every
// cycle to a CSV file and counts deadline misses.
#ifndef T2M_HW_DEPLOY_NODE_H_
#define T2M_HW_DEPLOY_NODE_H_

#include <atomic>
#include <memory>
#include <string>

#include "hw/bridge_config.h"
#include "hw/hand_safety.h"
#include "hw/loop_timer.h"
#include "sim/control/controller.h"
#include "sim/task/env_assembly.h"
#include "sim/task/env_params.h"

namespace t2m::hw {

struct DeployOptions {
  double duration = 10;  // s of control, 0 = until stopped
  std::string log_path;  // per-cycle CSV (written atomically at the end)
  // Run at a deploy.rate other than the policy's (a rate study); refused
  // otherwise, since a policy's dynamics are those of its rate.
  bool allow_rate_mismatch = false;
  // Apply the env's policy-side randomization (action noise, action and
  // frame latency, drops, observation noise) with sim::ActionPipeline, as
  // the training env does: with hwsim's `trained` reality (its physics and
  // joint noise) a deploy is then the training env over DDS. Off on a real
  // hand. Draws from `noise_seed`.
  bool training_noise = false;
  uint64_t noise_seed = 1;
  // Refuse a hand that announces another actuation than the policy's
  // (hw/hand_contract.h); false for --any-actuation and model-based
  // controllers, which command any hand.
  bool check_actuation = true;
};

// `config` with its rates resolved for a controller made for `env`:
// deploy.rate 0 is the policy's rate, hand.rate 0 the env's joint loop.
// Throws std::invalid_argument when deploy.rate is another rate than the
// policy's and `allow_rate_mismatch` is false.
BridgeConfig ResolveDeployRates(const BridgeConfig& config,
                                const sim::EnvParams& env,
                                bool allow_rate_mismatch);

struct DeploySummary {
  LoopStats loop;  // the control loop
  int64_t commands_sent = 0;
  int64_t stale_state_cycles = 0;  // cycles without a new joint state
  double max_state_age = 0;        // s, stamp age when used
  bool lid_seen = false;           // a simulated hand reported its lid
  double lid_rotation = 0;         // rad, over the run (simulation only)
  HandMode last_hand_mode = HandMode::kIdle;
  uint64_t hand_rejected = 0;  // commands the hand reports rejecting
  std::string hand;  // what the hand announced (DescribeHand), "" = nothing
  std::string Describe() const;
};

// `assembly` is the env the controller was made for: its scene, encoder
// and settings are the observation and action code's.
DeploySummary RunDeploy(const BridgeConfig& config,
                        const sim::EnvAssembly& assembly,
                        sim::Controller& controller,
                        const DeployOptions& options,
                        const std::atomic<bool>& stop);

}  // namespace t2m::hw

#endif  // T2M_HW_DEPLOY_NODE_H_
