#include "rl/ppo_trainer.h"

#include <torch/torch.h>

#include <algorithm>
#include <future>
#include <stdexcept>
#include <string>

#include "common/stopwatch.h"
#include "rl/blas_library.h"
#include "rl/distributed/rank_merge.h"

namespace t2m::rl {
namespace {

ActorCriticShape ShapeOf(const VectorEnv& env, const PpoParams& params) {
  return {env.obs_dim(), env.state_dim(), env.action_dim(), params.actor_hidden,
          params.critic_hidden};
}

PpoParams Validated(const PpoParams& params) {
  params.Validate();
  return params;
}

}  // namespace

PpoTrainer::PpoTrainer(VectorEnv& env, const PpoParams& params,
                       distributed::ProcessGroup* group)
    : env_(env),
      params_(Validated(params)),
      group_(group && group->world_size() > 1 ? group : nullptr),
      collector_(env, params_, ShapeOf(env, params_)),
      current_(params_.horizon, env.num_envs(), env.obs_dim(), env.state_dim(),
               env.action_dim()),
      pending_(params_.horizon, env.num_envs(), env.obs_dim(), env.state_dim(),
               env.action_dim()) {
  torch::set_num_threads(params.torch_threads);
  SetBlasThreads(params.torch_threads);  // no spinning BLAS threads beside
  torch::manual_seed(params.seed);
  model_ = ActorCritic(ShapeOf(env, params_), params.init_log_std);
  optimizer_ = std::make_unique<torch::optim::Adam>(
      model_->parameters(),
      torch::optim::AdamOptions(params.learning_rate).eps(1e-8));
  norms_ = {RunningMeanStd(env.obs_dim()), RunningMeanStd(env.state_dim()),
            RunningMeanStd(1), params.obs_clip};
  state_.learning_rate = params.learning_rate;
  SyncFromRankZero();
}

// Rank r's streams are offset by r·2^40: distinct for any run length.
uint64_t PpoTrainer::NoiseSeed(long rollout) const {
  const uint64_t rank = group_ ? static_cast<uint64_t>(group_->rank()) : 0;
  return params_.seed * 7919ull + static_cast<uint64_t>(rollout) + (rank << 40);
}

uint64_t PpoTrainer::ShuffleSeed(long rollout) const {
  const uint64_t rank = group_ ? static_cast<uint64_t>(group_->rank()) : 0;
  return params_.seed * 15485863ull + static_cast<uint64_t>(rollout) +
         (rank << 40);
}

void PpoTrainer::MergeAcrossRanks(const Rollout& rollout,
                                  IterationStats& stats) {
  // Every rank started this rollout from the same (merged) statistics.
  const std::vector<Moments> global = distributed::AllReduceMoments(
      *group_, {rollout.obs_moments, rollout.state_moments});
  norms_.obs.Merge(global[0]);
  norms_.state.Merge(global[1]);
  // Task metrics: means over ranks, except the episode counts (sums).
  std::vector<double> values{stats.mean_reward};
  for (const auto& [name, value] : stats.env_metrics) values.push_back(value);
  torch::Tensor sums = torch::tensor(values, torch::kFloat64);
  group_->AllReduceSum(sums, "metrics all-reduce");
  const double* s = sums.data_ptr<double>();
  const double ranks = group_->world_size();
  stats.mean_reward = s[0] / ranks;
  for (size_t m = 0; m < stats.env_metrics.size(); ++m) {
    auto& [name, value] = stats.env_metrics[m];
    value = name.rfind("episodes_", 0) == 0 ? s[m + 1] : s[m + 1] / ranks;
  }
}

void PpoTrainer::Adopt(const Rollout& rollout, IterationStats& stats) {
  if (rollout.index != state_.iteration)  // a pipeline bug, never data
    throw std::logic_error("PPO would update on rollout " +
                           std::to_string(rollout.index) + " at iteration " +
                           std::to_string(state_.iteration));
  if (!group_) {
    norms_.obs = rollout.obs_stats;
    norms_.state = rollout.state_stats;
  }
  for (double r : rollout.finished_returns) {
    state_.episode_return =
        state_.have_return ? 0.95 * state_.episode_return + 0.05 * r : r;
    state_.have_return = true;
  }
  stats.env_metrics = rollout.env_metrics;
  stats.mean_reward = rollout.mean_reward;
  stats.seconds_physics = rollout.seconds_physics;
  stats.seconds_inference = rollout.seconds_inference;
  stats.policy_lag = state_.iteration - rollout.collected_at_iteration;
  stats.rollout_index = rollout.index;
  if (group_) MergeAcrossRanks(rollout, stats);
}

IterationStats PpoTrainer::Iterate() {
  const common::Stopwatch iteration_watch;
  const long k = state_.iteration;
  IterationStats stats;
  // Fresh episodes at checkpoint boundaries keep resume bit for bit; no
  // rollout is ever collected across one (see `prefetch` below).
  if (needs_reset_ || k % params_.checkpoint_every == 0) {
    needs_reset_ = false;
    pending_ready_ = false;
    const uint64_t rank = group_ ? static_cast<uint64_t>(group_->rank()) : 0;
    collector_.ResetEpisodes(params_.seed * 1000003ull + k + (rank << 40));
  }
  if (pending_ready_) {
    std::swap(current_, pending_);
    pending_ready_ = false;
  } else {
    collector_.SyncBehaviour(model_, norms_);
    collector_.Collect(NoiseSeed(k), k, k, current_);
  }
  Adopt(current_, stats);
  const long steps = static_cast<long>(env_.num_envs()) * params_.horizon *
                     (group_ ? group_->world_size() : 1);
  const bool prefetch = params_.overlap &&
                        (k + 1) % params_.checkpoint_every != 0 &&
                        state_.env_steps + steps < params_.total_steps;
  std::future<void> collecting;
  if (prefetch) {
    // Rollout k+1 with the policy and normalizers from before update k.
    collector_.SyncBehaviour(model_, norms_);
    collecting = std::async(std::launch::async, [this, k] {
      collector_.Collect(NoiseSeed(k + 1), k + 1, k, pending_);
    });
  }
  const common::Stopwatch update_watch;
  try {
    Update(current_, stats);
  } catch (...) {
    if (collecting.valid()) collecting.wait();  // never leave it running
    throw;
  }
  stats.seconds_update = update_watch.Seconds();
  if (collecting.valid()) {
    const common::Stopwatch wait_watch;
    collecting.get();  // rethrows a failure of the collection
    stats.seconds_wait = wait_watch.Seconds();
    pending_ready_ = true;
  }
  state_.iteration += 1;
  state_.env_steps += steps;
  stats.iteration = state_.iteration;
  stats.env_steps = state_.env_steps;
  stats.episode_return = state_.episode_return;
  stats.steps_per_second = steps / iteration_watch.Seconds();
  if (group_) stats.seconds_allreduce = group_->TakeCollectiveSeconds();
  return stats;
}

void PpoTrainer::SaveCheckpoint(const std::string& path, bool with_optimizer) {
  rl::SaveCheckpoint(path, model_, with_optimizer ? optimizer_.get() : nullptr,
                     norms_, state_, &metadata_);
}

void PpoTrainer::LoadCheckpoint(const std::string& path) {
  state_ = rl::LoadCheckpoint(path, model_, optimizer_.get(), norms_);
  AfterLoad();
}

void PpoTrainer::InitializeFrom(const std::string& path) {
  const TrainingState fresh = state_;
  rl::LoadCheckpoint(path, model_, nullptr, norms_);
  state_ = fresh;  // only the weights and normalizers are the policy's
  AfterLoad();
}

void PpoTrainer::SyncFromRankZero() {
  if (!group_) return;
  const std::string mine =
      group_->rank() == 0
          ? SerializeCheckpoint(model_, optimizer_.get(), norms_, state_)
          : std::string();
  const std::string bytes = distributed::BroadcastBytes(*group_, mine);
  if (group_->rank() == 0) return;
  state_ = LoadCheckpointBytes(bytes, "rank 0's training state", model_,
                               optimizer_.get(), norms_);
  AfterLoad();
}

void PpoTrainer::AfterLoad() {
  norms_.obs_clip = params_.obs_clip;  // the running config's clip applies
  needs_reset_ = true;
  pending_ready_ = false;
  for (auto& group : optimizer_->param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options())
        .lr(state_.learning_rate);
}

}  // namespace t2m::rl
