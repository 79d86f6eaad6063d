#include "rl/ppo_trainer.h"

#include <cmath>

#include <torch/nn/utils/clip_grad.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstring>

#include "rl/gae.h"

namespace t2m::rl {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

PpoTrainer::PpoTrainer(VectorEnv& env, const PpoParams& params)
    : env_(env), params_(params) {
  params_.Validate();
  torch::set_num_threads(params.torch_threads);
  ActorCriticShape shape{env.obs_dim(), env.state_dim(), env.action_dim(),
                         params.actor_hidden, params.critic_hidden};
  torch::manual_seed(params.seed);
  model_ = ActorCritic(shape, params.init_log_std);
  optimizer_ = std::make_unique<torch::optim::Adam>(
      model_->parameters(),
      torch::optim::AdamOptions(params.learning_rate).eps(1e-8));
  norms_ = {RunningMeanStd(env.obs_dim()), RunningMeanStd(env.state_dim()),
            RunningMeanStd(1), params.obs_clip};
  state_.learning_rate = params.learning_rate;
  const int t = params.horizon, n = env.num_envs();
  obs_ = torch::zeros({t, n, env.obs_dim()});
  states_ = torch::zeros({t, n, env.state_dim()});
  actions_ = torch::zeros({t, n, env.action_dim()});
  means_ = torch::zeros({t, n, env.action_dim()});
  log_probs_ = torch::zeros({t, n});
  values_ = torch::zeros({t, n});
  rewards_ = torch::zeros({t, n});
  next_values_ = torch::zeros({t, n});
  terminated_ = torch::zeros({t, n}, torch::kUInt8);
  done_ = torch::zeros({t, n}, torch::kUInt8);
  episode_return_acc_.assign(n, 0.0);
}

torch::Tensor PpoTrainer::NormalizedRows(const float* rows, int count,
                                         RunningMeanStd& stats, bool update) {
  torch::Tensor out = torch::empty({count, stats.dim()});
  std::memcpy(out.data_ptr<float>(), rows, sizeof(float) * count * stats.dim());
  if (update) stats.Update(out.data_ptr<float>(), count);
  stats.Normalize(out.data_ptr<float>(), count,
                  static_cast<float>(params_.obs_clip));
  return out;
}

void PpoTrainer::Collect(IterationStats& stats) {
  const int n = env_.num_envs(), horizon = params_.horizon;
  const float scale = static_cast<float>(params_.reward_scale);
  torch::NoGradGuard no_grad;
  rollout_log_std_ = model_->log_std().detach().clone();
  std::vector<std::pair<std::string, double>> metrics;
  double reward_sum = 0;
  for (int t = 0; t < horizon; ++t) {
    auto start = Clock::now();
    const torch::Tensor obs = NormalizedRows(env_.obs(), n, norms_.obs, true);
    const torch::Tensor state =
        NormalizedRows(env_.state(), n, norms_.state, true);
    const torch::Tensor mean = model_->Mean(obs);
    torch::Tensor value = model_->Value(state);
    const torch::Tensor action =
        mean + torch::exp(rollout_log_std_) * torch::randn_like(mean);
    obs_[t].copy_(obs);
    states_[t].copy_(state);
    means_[t].copy_(mean);
    actions_[t].copy_(action);
    log_probs_[t].copy_(GaussianLogProb(mean, rollout_log_std_, action));
    float* v = value.data_ptr<float>();
    if (params_.normalize_value)
      for (int i = 0; i < n; ++i) v[i] = norms_.value.Denormalize(v[i]);
    values_[t].copy_(value);
    if (t > 0) {
      // V(s_t) is the next value of step t−1 where that step did not end.
      auto next = next_values_[t - 1];
      const auto ended = done_[t - 1].to(torch::kBool);
      next.copy_(torch::where(ended, next, value));
    }
    stats.seconds_inference += Since(start);

    start = Clock::now();
    const torch::Tensor contiguous = action.contiguous();
    env_.Step(contiguous.data_ptr<float>());
    stats.seconds_physics += Since(start);

    start = Clock::now();
    float* r = rewards_[t].data_ptr<float>();
    uint8_t* term = terminated_[t].data_ptr<uint8_t>();
    uint8_t* done = done_[t].data_ptr<uint8_t>();
    float* next = next_values_[t].data_ptr<float>();
    std::vector<int> truncated_rows;
    for (int i = 0; i < n; ++i) {
      r[i] = env_.reward()[i] * scale;
      reward_sum += env_.reward()[i];
      term[i] = env_.terminated()[i];
      done[i] = env_.terminated()[i] || env_.truncated()[i];
      next[i] = 0;
      episode_return_acc_[i] += env_.reward()[i];
      if (done[i]) {
        state_.episode_return =
            state_.have_return
                ? 0.95 * state_.episode_return + 0.05 * episode_return_acc_[i]
                : episode_return_acc_[i];
        state_.have_return = true;
        episode_return_acc_[i] = 0;
      }
      if (env_.truncated()[i] && !env_.terminated()[i])
        truncated_rows.push_back(i);
    }
    if (!truncated_rows.empty()) {
      // Timeout bootstrap: the value of the state the episode was cut at.
      const int k = static_cast<int>(truncated_rows.size());
      std::vector<float> rows(static_cast<size_t>(k) * env_.state_dim());
      for (int j = 0; j < k; ++j)
        std::memcpy(&rows[j * env_.state_dim()],
                    env_.final_state() + truncated_rows[j] * env_.state_dim(),
                    sizeof(float) * env_.state_dim());
      const torch::Tensor final_state =
          NormalizedRows(rows.data(), k, norms_.state, false);
      torch::Tensor fv = model_->Value(final_state);
      for (int j = 0; j < k; ++j) {
        float value_j = fv[j].item<float>();
        next[truncated_rows[j]] = params_.normalize_value
                                      ? norms_.value.Denormalize(value_j)
                                      : value_j;
      }
    }
    metrics.clear();
    env_.StepMetrics(metrics);
    if (stats.env_metrics.empty())
      stats.env_metrics = metrics;
    else
      for (size_t m = 0; m < metrics.size(); ++m)
        stats.env_metrics[m].second += metrics[m].second;
    stats.seconds_inference += Since(start);
  }
  // Bootstrap the last step from the current states.
  const torch::Tensor state =
      NormalizedRows(env_.state(), n, norms_.state, false);
  torch::Tensor value = model_->Value(state);
  float* v = value.data_ptr<float>();
  if (params_.normalize_value)
    for (int i = 0; i < n; ++i) v[i] = norms_.value.Denormalize(v[i]);
  auto last = next_values_[horizon - 1];
  last.copy_(torch::where(done_[horizon - 1].to(torch::kBool), last, value));
  for (auto& [name, total] : stats.env_metrics)
    if (name.rfind("episodes_", 0) != 0) total /= horizon;
  stats.mean_reward = reward_sum / (double(n) * horizon);
}

void PpoTrainer::Update(IterationStats& stats) {
  const int n = env_.num_envs(), horizon = params_.horizon, batch = n * horizon;
  torch::Tensor advantages = torch::zeros({horizon, n}),
                returns = torch::zeros({horizon, n});
  ComputeGae(horizon, n, rewards_.data_ptr<float>(), values_.data_ptr<float>(),
             next_values_.data_ptr<float>(), terminated_.data_ptr<uint8_t>(),
             done_.data_ptr<uint8_t>(), static_cast<float>(params_.gamma),
             static_cast<float>(params_.lambda), advantages.data_ptr<float>(),
             returns.data_ptr<float>());
  torch::Tensor old_values = values_.clone();
  if (params_.normalize_value) {
    norms_.value.Update(returns.data_ptr<float>(), batch);
    float* rv = returns.data_ptr<float>();
    float* ov = old_values.data_ptr<float>();
    for (int i = 0; i < batch; ++i) {
      rv[i] = norms_.value.NormalizeOne(rv[i]);
      ov[i] = norms_.value.NormalizeOne(ov[i]);
    }
  }
  advantages = advantages.reshape({batch});
  advantages = (advantages - advantages.mean()) / (advantages.std() + 1e-8);
  returns = returns.reshape({batch});
  old_values = old_values.reshape({batch});
  const auto obs = obs_.reshape({batch, -1}),
             states = states_.reshape({batch, -1});
  const auto actions = actions_.reshape({batch, -1}),
             means = means_.reshape({batch, -1});
  const auto old_log_probs = log_probs_.reshape({batch});
  const float clip = static_cast<float>(params_.clip);
  const double bc_weight =
      demos_.obs.defined() && params_.bc_weight > 0
          ? params_.bc_weight * std::pow(params_.bc_decay, state_.iteration)
          : 0.0;
  const int bc_batch = demos_.obs.defined()
                           ? std::min(params_.minibatch_size, demos_.size())
                           : 0;
  int updates = 0;
  double lr = state_.learning_rate;
  for (int epoch = 0; epoch < params_.mini_epochs; ++epoch) {
    const torch::Tensor order = torch::randperm(batch, torch::kInt64);
    for (int begin = 0; begin + params_.minibatch_size <= batch;
         begin += params_.minibatch_size) {
      const auto idx = order.slice(0, begin, begin + params_.minibatch_size);
      const auto mean = model_->Mean(obs.index_select(0, idx));
      const auto log_std = model_->log_std();
      const auto log_prob =
          GaussianLogProb(mean, log_std, actions.index_select(0, idx));
      const auto adv = advantages.index_select(0, idx);
      const auto ratio =
          torch::exp(log_prob - old_log_probs.index_select(0, idx));
      const auto surrogate =
          -torch::min(ratio * adv,
                      torch::clamp(ratio, 1 - clip, 1 + clip) * adv)
               .mean();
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
        const auto pick =
            torch::randint(demos_.size(), {bc_batch}, torch::kInt64);
        const auto demo_obs = NormalizedRows(
            demos_.obs.index_select(0, pick).contiguous().data_ptr<float>(),
            bc_batch, norms_.obs, false);
        const auto bc = torch::mse_loss(model_->Mean(demo_obs),
                                        demos_.actions.index_select(0, pick));
        loss = loss + bc_weight * bc;
        stats.bc_loss += bc.item<double>();
      }
      const double loss_value = loss.item<double>();
      if (!std::isfinite(loss_value))
        throw std::runtime_error(
            "training diverged at iteration " +
            std::to_string(state_.iteration + 1) + ": the PPO loss is " +
            std::to_string(loss_value) +
            " (check the reward weights and ppo.* settings); nothing of this "
            "iteration was saved");
      optimizer_->zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(model_->parameters(),
                                        params_.grad_norm);
      optimizer_->step();
      const double kl = GaussianKl(means.index_select(0, idx), rollout_log_std_,
                                   mean.detach(), log_std.detach())
                            .mean()
                            .item<double>();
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

IterationStats PpoTrainer::Iterate() {
  const auto start = Clock::now();
  // Fresh episodes at checkpoint boundaries keep resume bit-for-bit.
  if (needs_reset_ || state_.iteration % params_.checkpoint_every == 0) {
    needs_reset_ = false;
    env_.Reset(params_.seed * 1000003ull + state_.iteration);
    std::fill(episode_return_acc_.begin(), episode_return_acc_.end(), 0.0);
  }
  torch::manual_seed(params_.seed * 7919ull + state_.iteration);
  IterationStats stats;
  Collect(stats);
  const auto update_start = Clock::now();
  Update(stats);
  stats.seconds_update = Since(update_start);
  state_.iteration += 1;
  state_.env_steps += static_cast<long>(env_.num_envs()) * params_.horizon;
  stats.iteration = state_.iteration;
  stats.env_steps = state_.env_steps;
  stats.episode_return = state_.episode_return;
  stats.steps_per_second = env_.num_envs() * params_.horizon / Since(start);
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
  for (auto& group : optimizer_->param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options())
        .lr(state_.learning_rate);
}

}  // namespace t2m::rl
