// The tactile autoencoder's dataset: taxel readings from rollouts.
#ifndef T2M_RL_TACTILE_DATASET_H_
#define T2M_RL_TACTILE_DATASET_H_

#include <torch/types.h>

#include "rl/tactile_pretraining.h"
#include "sim/task/env_params.h"

namespace t2m::rl {

// Rollouts: half the envs run the scripted squeeze-and-rotate motion, half
// random actions, with the env's randomization; every step's readings are
// a sample. Returns [samples × features].
torch::Tensor CollectTactileDataset(const sim::EnvParams& env,
                                    const TactilePretrainParams& params);

}  // namespace t2m::rl

#endif  // T2M_RL_TACTILE_DATASET_H_
