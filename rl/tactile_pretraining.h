// Pretraining the tactile autoencoder on a dataset of readings
// (tactile_dataset.h): reconstruction MSE, a held-out split, Adam.
#ifndef T2M_RL_TACTILE_PRETRAINING_H_
#define T2M_RL_TACTILE_PRETRAINING_H_

#include <cstdint>

#include "rl/tactile_autoencoder.h"

namespace t2m::rl {

struct TactilePretrainParams {
  int envs = 32;
  int steps = 400;  // rollout steps per env for the dataset
  int hidden = 64;
  int latent = 16;
  int epochs = 30;
  int minibatch = 256;
  double learning_rate = 1e-3;
  uint64_t seed = 1;
  int threads = 2;
};

struct TactilePretrainResult {
  int samples = 0;
  double train_mse = 0, test_mse = 0;
  double mean_predictor_mse = 0;  // test MSE of predicting the train mean
};

TactilePretrainResult PretrainTactileAutoencoder(
    const torch::Tensor& data, const TactilePretrainParams& params,
    TactileAutoencoder& model);

}  // namespace t2m::rl

#endif  // T2M_RL_TACTILE_PRETRAINING_H_
