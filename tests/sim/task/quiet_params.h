// EnvParams without action and joint noise, for tests that compare an
// episode with a formula or with another episode.
#ifndef T2M_TESTS_SIM_TASK_QUIET_PARAMS_H_
#define T2M_TESTS_SIM_TASK_QUIET_PARAMS_H_

#include "sim/task/env_params.h"

namespace t2m::sim {

inline EnvParams QuietParams() {
  EnvParams p;
  p.randomization.action_noise = false;
  p.randomization.joint_noise = false;
  return p;
}

}  // namespace t2m::sim

#endif  // T2M_TESTS_SIM_TASK_QUIET_PARAMS_H_
