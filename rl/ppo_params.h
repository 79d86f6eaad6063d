// PPO hyperparameters (defaults from the issue and the baseline code), all
// settable in the YAML "ppo:" section or with --set ppo.<key>=<value>; their
// keys, ranges and help are declared in ppo_params.cc.
#ifndef T2M_RL_PPO_PARAMS_H_
#define T2M_RL_PPO_PARAMS_H_

#include <string>
#include <vector>

#include "common/config_fields.h"

namespace t2m::rl {

struct PpoParams {
  std::vector<int> actor_hidden = {256, 256, 128};   // ELU MLP
  std::vector<int> critic_hidden = {256, 256, 128};  // on the critic state
  double init_log_std = 0.0;
  // Batch 256 × 16 = 4096 samples, 2 epochs of 2 minibatches: large
  // minibatches keep libtorch's CPU kernels efficient; 2 epochs learn as
  // well as 4 on two seeds at half the update (docs/results/throughput.md).
  int num_envs = 256;
  int horizon = 16;  // steps per env per iteration
  int mini_epochs = 2;
  int minibatch_size = 2048;  // samples per gradient step
  double learning_rate = 5e-4;
  bool adaptive_lr = true;  // adaptive-KL schedule
  double kl_threshold = 0.016;
  double gamma = 0.99;
  double lambda = 0.95;
  double clip = 0.2;  // surrogate and value clip
  double critic_coef = 4.0;
  double entropy_coef = 0.0;
  double bounds_coef = 0.005;  // penalty on |μ| beyond 1.1
  double grad_norm = 1.0;
  double reward_scale = 0.01;
  double obs_clip = 10.0;  // after normalization
  bool normalize_value = true;
  long total_steps = 2'000'000;  // policy steps summed over envs
  int checkpoint_every = 63;  // iterations; 63 × 16 ≈ one 1000-step episode
  int threads = 2;            // env worker threads
  // libtorch intra-op threads for inference and the update. On 2 cores, 1
  // and 2 are equal within run-to-run noise (6.6-7.9k steps/s,
  // docs/results/throughput.md); 1
  // keeps runs reproducible.
  int torch_threads = 1;
  unsigned long seed = 1;
  // Overlapped training: the workers collect rollout k+1 with the policy
  // from before update k while the learner updates on rollout k (one
  // iteration of policy lag; the update uses the stored behaviour
  // log-probabilities). false = collect, then update (synchronous). Both
  // resume bit for bit from a checkpoint_every boundary. On 2 cores with
  // OpenBLAS on one thread (SetBlasThreads) overlapped is the faster:
  // 11.7k vs 10.3k steps/s at 60 Hz, 3.2k vs 3.1k at 10 Hz
  // (docs/results/throughput.md).
  bool overlap = true;
  // Warm start from demonstrations (train --warm-start): behaviour cloning
  // of the actor's mean and regression of the critic on the demos' returns,
  // then optionally a BC term in the PPO loss, weight bc_weight·bc_decay^i
  // at iteration i (demo-augmented policy gradient; 0 = off).
  int warm_start_epochs = 30;  // passes over the demos before PPO
  int warm_start_batch = 512;  // samples per BC gradient step
  double bc_weight = 0.0;
  double bc_decay = 0.98;

  // The ranges of PpoFields(), then the layer lists and minibatch_size <=
  // num_envs × horizon; throws std::invalid_argument naming the key.
  void Validate() const;
};

// Every ppo.* key, declared once (key, range, unit, help): train_config.cc
// parses with it and docs/config.md lists it.
const common::ConfigFields<PpoParams>& PpoFields();

}  // namespace t2m::rl

#endif  // T2M_RL_PPO_PARAMS_H_
