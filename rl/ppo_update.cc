// PpoTrainer::Update: the clipped-surrogate PPO update on one rollout, with
// per-phase timings (forward and losses, backward, clipping + Adam) so that
// a run's metrics.csv is its own profile.
#include <torch/torch.h>
// clang-format off: clip_grad.h needs torch.h before it.
#include <ATen/CPUGeneratorImpl.h>
#include <torch/nn/utils/clip_grad.h>
// clang-format on

#include <algorithm>
#include <cmath>

#include "common/stopwatch.h"
#include "rl/distributed/rank_merge.h"
#include "rl/gae.h"
#include "rl/ppo_loss.h"
#include "rl/ppo_trainer.h"

namespace t2m::rl {
namespace {

void RequireFiniteLoss(double loss, long iteration) {
  if (!std::isfinite(loss))
    throw std::runtime_error(
        "training diverged at iteration " + std::to_string(iteration) +
        ": the PPO loss is " + std::to_string(loss) +
        " (check the reward weights and ppo.* settings); nothing of this "
        "iteration was saved");
}

}  // namespace

torch::Tensor PpoTrainer::NormalizedAdvantages(const torch::Tensor& a) {
  if (!group_) return (a - a.mean()) / (a.std() + 1e-8);
  // Over every rank's samples (std unbiased, as torch's).
  const Moments local = Moments::Of(a.contiguous().data_ptr<float>(),
                                    static_cast<int>(a.numel()), 1);
  const Moments global = distributed::AllReduceMoments(*group_, {local})[0];
  const double std =
      std::sqrt(global.var[0] * global.count / std::max(global.count - 1, 1.0));
  return (a - global.mean[0]) / (std + 1e-8);
}

void PpoTrainer::Update(const Rollout& rollout, IterationStats& stats) {
  const int n = env_.num_envs(), horizon = params_.horizon, batch = n * horizon;
  torch::Tensor advantages = torch::zeros({horizon, n}),
                returns = torch::zeros({horizon, n});
  ComputeGae(
      horizon, n, rollout.rewards.data_ptr<float>(),
      rollout.values.data_ptr<float>(), rollout.next_values.data_ptr<float>(),
      rollout.terminated.data_ptr<uint8_t>(), rollout.done.data_ptr<uint8_t>(),
      static_cast<float>(params_.gamma), static_cast<float>(params_.lambda),
      advantages.data_ptr<float>(), returns.data_ptr<float>());
  const auto obs = rollout.obs.reshape({batch, -1}),
             states = rollout.states.reshape({batch, -1});
  const auto actions = rollout.actions.reshape({batch, -1});
  // Decoupled PPO (Hilton et al. 2021) when the rollout is one update old:
  // the clip is around the proximal policy (the learner at the start of
  // this update), and the behaviour policy enters as an importance weight
  // π_prox/π_behaviour on each sample. Clipping around a stale behaviour
  // policy would pull the learner back towards it (measured: 2x the KL,
  // slower learning). Without lag the two coincide and nothing is added.
  const bool lagged = rollout.collected_at_iteration != state_.iteration;
  torch::Tensor prox_means = rollout.means.reshape({batch, -1}),
                prox_log_std = rollout.log_std,
                prox_log_probs = rollout.log_probs.reshape({batch}), is_weight,
                old_values = rollout.values.clone();
  if (lagged) {
    torch::NoGradGuard no_grad;
    prox_means = model_->Mean(obs);
    prox_log_std = model_->log_std().detach().clone();
    prox_log_probs = GaussianLogProb(prox_means, prox_log_std, actions);
    is_weight =
        BehaviourWeights(prox_log_probs, rollout.log_probs.reshape({batch}));
    // The value clip is around the proximal critic too (denormalized with
    // the value statistics it was trained under).
    const torch::Tensor v = model_->Value(states).contiguous();
    float* ov = old_values.data_ptr<float>();
    const float* pv = v.data_ptr<float>();
    for (int i = 0; i < batch; ++i)
      ov[i] = params_.normalize_value ? norms_.value.Denormalize(pv[i]) : pv[i];
  }
  if (params_.normalize_value) {
    if (group_)
      norms_.value.Merge(distributed::AllReduceMoments(
          *group_, {Moments::Of(returns.data_ptr<float>(), batch, 1)})[0]);
    else
      norms_.value.Update(returns.data_ptr<float>(), batch);
    float* rv = returns.data_ptr<float>();
    float* ov = old_values.data_ptr<float>();
    for (int i = 0; i < batch; ++i) {
      rv[i] = norms_.value.NormalizeOne(rv[i]);
      ov[i] = norms_.value.NormalizeOne(ov[i]);
    }
  }
  advantages = advantages.reshape({batch});
  advantages = NormalizedAdvantages(advantages);
  returns = returns.reshape({batch});
  old_values = old_values.reshape({batch});
  const float clip = static_cast<float>(params_.clip);
  const double bc_weight =
      demos_.obs.defined() && params_.bc_weight > 0
          ? params_.bc_weight * std::pow(params_.bc_decay, state_.iteration)
          : 0.0;
  const int bc_batch = demos_.obs.defined()
                           ? std::min(params_.minibatch_size, demos_.size())
                           : 0;
  at::Generator shuffle =
      at::detail::createCPUGenerator(ShuffleSeed(state_.iteration));
  int updates = 0;
  double lr = state_.learning_rate;
  for (int epoch = 0; epoch < params_.mini_epochs; ++epoch) {
    const torch::Tensor order =
        torch::randperm(batch, shuffle, torch::TensorOptions(torch::kInt64));
    for (int begin = 0; begin + params_.minibatch_size <= batch;
         begin += params_.minibatch_size) {
      common::Stopwatch watch;
      const auto idx = order.slice(0, begin, begin + params_.minibatch_size);
      const auto mean = model_->Mean(obs.index_select(0, idx));
      const auto log_std = model_->log_std();
      const auto log_prob =
          GaussianLogProb(mean, log_std, actions.index_select(0, idx));
      const auto adv = advantages.index_select(0, idx);
      const auto surrogate = ClippedSurrogate(
          log_prob, prox_log_probs.index_select(0, idx), adv, clip,
          lagged ? is_weight.index_select(0, idx) : torch::Tensor());
      const auto value = model_->Value(states.index_select(0, idx));
      const auto value_old = old_values.index_select(0, idx);
      const auto target = returns.index_select(0, idx);
      const auto value_clipped =
          value_old + torch::clamp(value - value_old, -clip, clip);
      const auto critic_loss =
          torch::max((value - target).pow(2), (value_clipped - target).pow(2))
              .mean();
      const auto bounds =
          (torch::relu(mean - 1.1).pow(2) + torch::relu(-1.1 - mean).pow(2))
              .sum(-1)
              .mean();
      const auto entropy = GaussianEntropy(log_std);
      auto loss = surrogate + 0.5 * params_.critic_coef * critic_loss +
                  params_.bounds_coef * bounds - params_.entropy_coef * entropy;
      if (bc_weight > 0) {
        // Demo-augmented policy gradient: keep the mean near the demos.
        const auto pick = torch::randint(demos_.size(), {bc_batch}, shuffle,
                                         torch::TensorOptions(torch::kInt64));
        const auto demo_obs = NormalizedRows(
            demos_.obs.index_select(0, pick).contiguous().data_ptr<float>(),
            bc_batch, norms_.obs, false, params_.obs_clip);
        const auto bc = torch::mse_loss(model_->Mean(demo_obs),
                                        demos_.actions.index_select(0, pick));
        loss = loss + bc_weight * bc;
        stats.bc_loss += bc.item<double>();
      }
      const double loss_value = loss.item<double>();
      // Distributed: checked after the average, so every rank stops alike.
      if (!group_) RequireFiniteLoss(loss_value, state_.iteration + 1);
      double kl = GaussianKl(prox_means.index_select(0, idx), prox_log_std,
                             mean.detach(), log_std.detach())
                      .mean()
                      .item<double>();
      stats.seconds_forward += watch.Lap();

      optimizer_->zero_grad();
      loss.backward();
      stats.seconds_backward += watch.Lap();
      if (group_) {
        std::vector<double> scalars{loss_value, kl};
        distributed::AverageGradients(*group_, model_->parameters(), scalars);
        RequireFiniteLoss(scalars[0], state_.iteration + 1);
        kl = scalars[1];
        watch.Lap();  // counted in seconds_allreduce
      }

      torch::nn::utils::clip_grad_norm_(model_->parameters(),
                                        params_.grad_norm);
      optimizer_->step();
      stats.seconds_optimizer += watch.Lap();
      if (params_.adaptive_lr) {
        if (kl > 2.0 * params_.kl_threshold)
          lr = std::max(lr / 1.5, 1e-6);
        else if (kl < 0.5 * params_.kl_threshold)
          lr = std::min(lr * 1.5, 1e-2);
        for (auto& group : optimizer_->param_groups())
          static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
      }
      stats.actor_loss += surrogate.item<double>();
      stats.critic_loss += critic_loss.item<double>();
      stats.bounds_loss += bounds.item<double>();
      stats.entropy += entropy.item<double>();
      stats.kl += kl;
      ++updates;
    }
  }
  if (updates > 0) {
    stats.actor_loss /= updates;
    stats.critic_loss /= updates;
    stats.bounds_loss /= updates;
    stats.entropy /= updates;
    stats.kl /= updates;
    stats.bc_loss /= updates;
  }
  state_.learning_rate = lr;
  stats.learning_rate = lr;
  if (!ParametersFinite(model_))
    throw std::runtime_error(
        "training diverged at iteration " +
        std::to_string(state_.iteration + 1) +
        ": the network's weights became non-finite; nothing of this "
        "iteration was saved");
}

}  // namespace t2m::rl
