// One collected batch of experience, [T steps, N envs, ...], with everything
// the PPO update needs from the policy that collected it (the behaviour
// policy): its log-probabilities, means, log-std and value estimates. With
// overlapped training the behaviour policy is one update behind the learner,
// so the update must use these stored values, never recompute them.
#ifndef T2M_RL_ROLLOUT_H_
#define T2M_RL_ROLLOUT_H_

#include <torch/types.h>

#include <string>
#include <utility>
#include <vector>

#include "rl/checkpoint.h"

namespace t2m::rl {

struct Rollout {
  Rollout() = default;
  Rollout(int horizon, int envs, int obs_dim, int state_dim, int action_dim);

  // Inputs as the behaviour policy saw them (normalized, clipped).
  torch::Tensor obs, states;
  torch::Tensor actions, means, log_probs;  // behaviour policy's
  torch::Tensor log_std;                    // behaviour policy's [A]
  // Rewards (scaled), the behaviour critic's values and next values
  // (denormalized), terminated and done (terminated or truncated) flags.
  torch::Tensor values, rewards, next_values, terminated, done;

  // The observation and state normalizers after this collection (they
  // become the trainer's when the rollout is used; the value normalizer is
  // the learner's alone).
  RunningMeanStd obs_stats, state_stats;
  // The moments of this rollout's own observations and states (what a
  // distributed run merges across ranks, rl/distributed/rank_merge.h).
  Moments obs_moments, state_moments;
  // Returns of the episodes that finished during the collection, in order.
  std::vector<double> finished_returns;
  // Per-step task metrics (summed over steps, "episodes_*" counts) and the
  // mean unscaled reward per env step.
  std::vector<std::pair<std::string, double>> env_metrics;
  double mean_reward = 0;
  double seconds_physics = 0, seconds_inference = 0;
  long index = -1;                   // the iteration that updates on it
  long collected_at_iteration = -1;  // trainer iteration of the behaviour
};

}  // namespace t2m::rl

#endif  // T2M_RL_ROLLOUT_H_
