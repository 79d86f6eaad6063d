#include "rl/ppo_trainer.h"

#include <torch/torch.h>

#include <algorithm>
#include <future>
#include <stdexcept>
#include <string>

#include "common/stopwatch.h"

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

PpoTrainer::PpoTrainer(VectorEnv& env, const PpoParams& params)
    : env_(env),
      params_(Validated(params)),
      collector_(env, params_, ShapeOf(env, params_)),
      current_(params_.horizon, env.num_envs(), env.obs_dim(), env.state_dim(),
               env.action_dim()),
      pending_(params_.horizon, env.num_envs(), env.obs_dim(), env.state_dim(),
               env.action_dim()) {
  torch::set_num_threads(params.torch_threads);
  torch::manual_seed(params.seed);
  model_ = ActorCritic(ShapeOf(env, params_), params.init_log_std);
  optimizer_ = std::make_unique<torch::optim::Adam>(
      model_->parameters(),
      torch::optim::AdamOptions(params.learning_rate).eps(1e-8));
  norms_ = {RunningMeanStd(env.obs_dim()), RunningMeanStd(env.state_dim()),
            RunningMeanStd(1), params.obs_clip};
  state_.learning_rate = params.learning_rate;
}

uint64_t PpoTrainer::NoiseSeed(long rollout) const {
  return params_.seed * 7919ull + static_cast<uint64_t>(rollout);
}

uint64_t PpoTrainer::ShuffleSeed(long rollout) const {
  return params_.seed * 15485863ull + static_cast<uint64_t>(rollout);
}

void PpoTrainer::Adopt(const Rollout& rollout, IterationStats& stats) {
  if (rollout.index != state_.iteration)  // a pipeline bug, never data
    throw std::logic_error("PPO would update on rollout " +
                           std::to_string(rollout.index) + " at iteration " +
                           std::to_string(state_.iteration));
  norms_.obs = rollout.obs_stats;
  norms_.state = rollout.state_stats;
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
    collector_.ResetEpisodes(params_.seed * 1000003ull + k);
  }
  if (pending_ready_) {
    std::swap(current_, pending_);
    pending_ready_ = false;
  } else {
    collector_.SyncBehaviour(model_, norms_);
    collector_.Collect(NoiseSeed(k), k, k, current_);
  }
  Adopt(current_, stats);
  const long steps = static_cast<long>(env_.num_envs()) * params_.horizon;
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
  return stats;
}

void PpoTrainer::SaveCheckpoint(const std::string& path, bool with_optimizer) {
  rl::SaveCheckpoint(path, model_, with_optimizer ? optimizer_.get() : nullptr,
                     norms_, state_);
}

void PpoTrainer::LoadCheckpoint(const std::string& path) {
  state_ = rl::LoadCheckpoint(path, model_, optimizer_.get(), norms_);
  norms_.obs_clip = params_.obs_clip;  // the running config's clip applies
  needs_reset_ = true;
  pending_ready_ = false;
  for (auto& group : optimizer_->param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options())
        .lr(state_.learning_rate);
}

}  // namespace t2m::rl
