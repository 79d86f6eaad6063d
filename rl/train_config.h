// A training config: the env sections (see sim/env_config.h) plus "ppo:".
// Overrides starting with "ppo." go to PpoParams, the rest to the env.
#ifndef T2M_RL_TRAIN_CONFIG_H_
#define T2M_RL_TRAIN_CONFIG_H_

#include <string>
#include <vector>

#include "rl/ppo_params.h"
#include "sim/task/env_params.h"

namespace t2m::rl {

struct TrainConfig {
  sim::EnvParams env;
  PpoParams ppo;
  std::string source_text;  // the YAML as loaded (saved beside the run)
};

TrainConfig LoadTrainConfig(const std::string& path,
                            const std::vector<std::string>& overrides = {});
TrainConfig ParseTrainConfig(const std::string& yaml,
                             const std::vector<std::string>& overrides = {},
                             const std::string& source = "<string>");

}  // namespace t2m::rl

#endif  // T2M_RL_TRAIN_CONFIG_H_
