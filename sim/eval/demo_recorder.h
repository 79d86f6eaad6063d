// Demonstrations for warm-starting RL: runs a Controller in the env for a
// few episodes and records what a learner needs (the actor observation, the
// action taken, the reward, the lid's motion and episode ends) as CSV, plus
// the lid angle over time of every episode.
#ifndef T2M_SIM_EVAL_DEMO_RECORDER_H_
#define T2M_SIM_EVAL_DEMO_RECORDER_H_

#include <memory>
#include <string>

#include "sim/control/controller.h"
#include "sim/task/env_assembly.h"
#include "sim/task/env_params.h"

namespace t2m::sim {

struct DemoParams {
  int episodes = 4;
  int steps = 600;  // policy steps per episode (10 s at 60 Hz)
  uint64_t seed = 1;
  // Keep only the `keep_best` episodes that turned the lid furthest (0: all).
  // A controller that turns some lids only sometimes (the MPC on the square)
  // then teaches the turning episodes, not the stalled ones.
  int keep_best = 0;
};

struct DemoSummary {
  int rows = 0;                       // of the kept episodes
  int recorded = 0;                   // episodes run
  int kept = 0;                       // episodes written
  double mean_return = 0;             // over the kept episodes
  double mean_rotation = 0;           // rad per kept episode
  double recorded_mean_rotation = 0;  // rad per recorded episode
  // episode,step,obs_*,state_*,act_*,reward,lid_delta,done: the actor's
  // observation, the critic's state, the action, the unscaled reward.
  std::string demos_csv;
  std::string lid_csv;  // episode,time,lid_angle,lid_rotation
};

// Records and returns both CSV texts (write them with WriteFileAtomically).
// Throws std::invalid_argument for settings that cannot be recorded
// (keep_best > episodes): called before any optimization or output.
void ValidateDemoParams(const DemoParams& demo);

DemoSummary RecordDemos(const EnvAssembly& env, Controller& controller,
                        const DemoParams& demo);

}  // namespace t2m::sim

#endif  // T2M_SIM_EVAL_DEMO_RECORDER_H_
