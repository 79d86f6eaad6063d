// Demonstrations for warm-starting PPO, read from a `tac2motion gait`
// demos.csv (sim::RecordDemos): observations, critic states, actions, and
// per-step discounted returns of the scaled reward.
#ifndef T2M_RL_DEMO_DATASET_H_
#define T2M_RL_DEMO_DATASET_H_

#include <torch/types.h>

#include <string>

namespace t2m::rl {

struct DemoDataset {
  torch::Tensor obs;      // [N, obs_dim]
  torch::Tensor states;   // [N, state_dim]
  torch::Tensor actions;  // [N, action_dim], in [-1, 1]
  torch::Tensor returns;  // [N], Σ_k γ^k·scale·r_{t+k} within the episode
  int episodes = 0;
  int size() const { return static_cast<int>(obs.size(0)); }
};

// `path` is a demos.csv or a folder holding one, or several of them
// separated by commas (e.g. one per lid shape; their episodes append). Throws
// std::runtime_error naming the file and line when malformed, and when its
// sizes differ from what the env expects (e.g. demos recorded with another
// tactile encoder).
DemoDataset LoadDemos(const std::string& path, int obs_dim, int state_dim,
                      int action_dim, double gamma, double reward_scale);

}  // namespace t2m::rl

#endif  // T2M_RL_DEMO_DATASET_H_
