// Runs the behaviour policy in a VectorEnv for one rollout. The collector
// keeps its own copy of the policy and of the normalizers, so that it can
// collect rollout k+1 in a worker thread while the learner updates the
// trainer's policy on rollout k (overlapped PPO): nothing it reads is
// written by the learner while it runs.
#ifndef T2M_RL_ROLLOUT_COLLECTOR_H_
#define T2M_RL_ROLLOUT_COLLECTOR_H_

#include <cstdint>
#include <vector>

#include "rl/actor_critic.h"
#include "rl/checkpoint.h"
#include "rl/ppo_params.h"
#include "rl/rollout.h"
#include "rl/vector_env.h"

namespace t2m::rl {

// Copies `count` rows into a new tensor [count, dim], optionally adds them
// to `stats`, then normalizes and clips them to ±clip.
torch::Tensor NormalizedRows(const float* rows, int count,
                             RunningMeanStd& stats, bool update, double clip);

class RolloutCollector {
 public:
  RolloutCollector(VectorEnv& env, const PpoParams& params,
                   const ActorCriticShape& shape);

  // The behaviour policy becomes a copy of `learner` and `norms`.
  void SyncBehaviour(ActorCritic& learner, const Normalizers& norms);
  // Fresh episodes in every env, deterministically from `seed`.
  void ResetEpisodes(uint64_t seed);
  // `horizon` steps of the behaviour policy; `noise_seed` draws the
  // exploration noise. Updates the collector's obs/state normalizers and
  // stores them in `out`. `index`: the rollout's number (the iteration that
  // will update on it); `behaviour_iteration`: the learner iteration the
  // behaviour policy was copied at. Called from one thread at a time.
  void Collect(uint64_t noise_seed, long index, long behaviour_iteration,
               Rollout& out);

 private:
  // Normalizes in place rows already copied into `rows` [count, dim].
  // With `batch`, the rows are added to `stats` and to `batch`.
  void NormalizeInPlace(const torch::Tensor& rows, RunningMeanStd& stats,
                        Moments* batch) const;
  // Denormalized values of the behaviour critic for normalized states.
  void Values(const torch::Tensor& states, float* out);

  VectorEnv& env_;
  PpoParams params_;
  ActorCritic behaviour_{nullptr};
  Normalizers norms_;
  std::vector<double> episode_return_;  // running return per env
  std::vector<int> truncated_rows_;
  std::vector<float> final_states_;
  std::vector<std::pair<std::string, double>> step_metrics_;
};

}  // namespace t2m::rl

#endif  // T2M_RL_ROLLOUT_COLLECTOR_H_
