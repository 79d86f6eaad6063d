// PPO (Schulman et al. 2017) as in rl_games / the baseline code: clipped
// surrogate and clipped value loss, GAE with timeout bootstrap, running
// normalization of observations, critic states and values, bounds loss,
// gradient-norm clipping and an adaptive-KL learning rate.
//
// Overlap (params.overlap): while the learner updates on rollout k, a worker
// thread collects rollout k+1 with a copy of the policy and normalizers from
// before the update (rollout_collector.h). At checkpoint_every boundaries
// the pipeline drains, so a checkpoint never has a rollout in flight.
//
// Determinism: the exploration noise and the minibatch order come from
// generators seeded from (seed, rollout index), and the envs restart fresh
// episodes every `checkpoint_every` iterations (and after a checkpoint is
// loaded), so a run resumed from a boundary checkpoint continues bit for bit
// in both modes (with 1 torch thread). The constructor sets torch's
// intra-op thread count to `params.torch_threads`.
//
// Distributed (a ProcessGroup of several ranks, decentralized as DD-PPO):
// every rank runs its own envs with its own seed streams; each minibatch
// step averages the gradients (and the loss and KL, so every rank adapts
// the learning rate alike) in one all-reduce; advantages and all three
// normalizers are merged over every rank's samples; env_steps and the
// budget count every rank's steps. The parameters stay bit identical on
// every rank; SyncFromRankZero makes the ranks start from rank 0's state.
#ifndef T2M_RL_PPO_TRAINER_H_
#define T2M_RL_PPO_TRAINER_H_

#include <torch/optim/adam.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rl/actor_critic.h"
#include "rl/checkpoint.h"
#include "rl/demo_dataset.h"
#include "rl/distributed/process_group.h"
#include "rl/ppo_params.h"
#include "rl/rollout.h"
#include "rl/rollout_collector.h"
#include "rl/vector_env.h"

namespace t2m::rl {

struct IterationStats {
  long iteration = 0;
  long env_steps = 0;
  double mean_reward = 0;  // unscaled, per env step
  double actor_loss = 0, critic_loss = 0, bounds_loss = 0, entropy = 0;
  double kl = 0, learning_rate = 0;
  double steps_per_second = 0;
  // Where the time went: collection (physics and inference, in the worker
  // thread when overlapped), the update and its parts (forward incl. the
  // losses, backward, gradient clipping + Adam), and the learner's wait
  // for the collector (0 when synchronous).
  double seconds_physics = 0, seconds_inference = 0, seconds_update = 0;
  double seconds_forward = 0, seconds_backward = 0, seconds_optimizer = 0;
  double seconds_wait = 0;
  double seconds_allreduce = 0;  // in collectives, incl. waiting for ranks
  long policy_lag = 0;     // updates between behaviour and learner (0 or 1)
  long rollout_index = 0;  // which rollout this iteration updated on
  double episode_return =
      0;  // mean return of episodes finished so far (recent)
  std::vector<std::pair<std::string, double>> env_metrics;  // averaged
  double bc_loss = 0;  // demo-augmented term (0 when off)
};

struct WarmStartStats {
  double actor_mse_before = 0, actor_mse_after = 0;    // on the demo actions
  double critic_mse_before = 0, critic_mse_after = 0;  // normalized returns
  int samples = 0, episodes = 0, gradient_steps = 0;
};

class PpoTrainer {
 public:
  // `group`: the ranks of a distributed run (outlives the trainer), or null.
  PpoTrainer(VectorEnv& env, const PpoParams& params,
             distributed::ProcessGroup* group = nullptr);

  IterationStats Iterate();

  // Before the first iteration: initializes the normalizers from the demos,
  // clones the demo actions into the actor's mean and regresses the critic
  // on the demo returns (params.warm_start_*); keeps the demos for the
  // decaying BC term when params.bc_weight > 0. ppo_warm_start.cc.
  WarmStartStats WarmStart(const DemoDataset& demos);

  // On --resume of a warm-started run: keeps the demos for the BC term only
  // (the cloning passes happened in the first session), so the continuation
  // optimizes the same loss.
  void KeepDemosForBc(const DemoDataset& demos) {
    if (params_.bc_weight > 0) demos_ = demos;
  }

  // Every file saved from now on carries `metadata` (rl/policy_file.h).
  void set_policy_metadata(PolicyMetadata metadata) {
    metadata_ = std::move(metadata);
  }
  void SaveCheckpoint(const std::string& path, bool with_optimizer = true);
  void LoadCheckpoint(const std::string& path);
  // A new run from a trained policy's (or checkpoint's) weights and
  // normalizers: a curriculum (a cylinder policy fine-tuned on the square).
  // The optimizer, the step count and the learning rate start fresh.
  // Throws std::runtime_error naming the file when its shape differs.
  void InitializeFrom(const std::string& path);
  // Every rank takes rank 0's parameters, optimizer state, normalizers and
  // progress (after rank 0 loaded a checkpoint or warm-started). A no-op
  // without a group.
  void SyncFromRankZero();

  ActorCritic& model() { return model_; }
  const Normalizers& normalizers() const { return norms_; }
  long iteration() const { return state_.iteration; }
  long env_steps() const { return state_.env_steps; }
  // The rollout the last iteration updated on (for tests and diagnostics).
  const Rollout& last_rollout() const { return current_; }

 private:
  // The clipped-surrogate update on `rollout` (ppo_update.cc).
  void Update(const Rollout& rollout, IterationStats& stats);
  // Takes the rollout's normalizer statistics and finished episodes.
  void Adopt(const Rollout& rollout, IterationStats& stats);
  // Merges the rollout's normalizer moments and task metrics over ranks.
  void MergeAcrossRanks(const Rollout& rollout, IterationStats& stats);
  // After a load: the running config's clip and learning rate, fresh
  // episodes, no rollout in flight.
  void AfterLoad();
  // Advantages normalized to mean 0, std 1 (over every rank's samples).
  torch::Tensor NormalizedAdvantages(const torch::Tensor& advantages);
  // Seeds per rollout index (and rank): exploration noise and minibatch
  // order.
  uint64_t NoiseSeed(long rollout) const;
  uint64_t ShuffleSeed(long rollout) const;

  VectorEnv& env_;
  PpoParams params_;
  distributed::ProcessGroup* group_;  // null: one process
  ActorCritic model_{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer_;
  Normalizers norms_;
  TrainingState state_;
  RolloutCollector collector_;
  Rollout current_, pending_;  // pending_: collected ahead (overlap)
  bool pending_ready_ = false;
  bool needs_reset_ = true;  // fresh episodes on the next iteration
  DemoDataset demos_;        // raw demos for the BC term (empty: none)
  PolicyMetadata metadata_;  // embedded in every saved file
};

}  // namespace t2m::rl

#endif  // T2M_RL_PPO_TRAINER_H_
