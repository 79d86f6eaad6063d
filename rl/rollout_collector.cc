#include "rl/rollout_collector.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <cstring>

#include "common/stopwatch.h"

namespace t2m::rl {
Rollout::Rollout(int horizon, int envs, int obs_dim, int state_dim,
                 int action_dim)
    : obs(torch::zeros({horizon, envs, obs_dim})),
      states(torch::zeros({horizon, envs, state_dim})),
      actions(torch::zeros({horizon, envs, action_dim})),
      means(torch::zeros({horizon, envs, action_dim})),
      log_probs(torch::zeros({horizon, envs})),
      log_std(torch::zeros({action_dim})),
      values(torch::zeros({horizon, envs})),
      rewards(torch::zeros({horizon, envs})),
      next_values(torch::zeros({horizon, envs})),
      terminated(torch::zeros({horizon, envs}, torch::kUInt8)),
      done(torch::zeros({horizon, envs}, torch::kUInt8)) {}

torch::Tensor NormalizedRows(const float* rows, int count,
                             RunningMeanStd& stats, bool update, double clip) {
  torch::Tensor out = torch::empty({count, stats.dim()});
  std::memcpy(out.data_ptr<float>(), rows, sizeof(float) * count * stats.dim());
  if (update) stats.Update(out.data_ptr<float>(), count);
  stats.Normalize(out.data_ptr<float>(), count, static_cast<float>(clip));
  return out;
}

RolloutCollector::RolloutCollector(VectorEnv& env, const PpoParams& params,
                                   const ActorCriticShape& shape)
    : env_(env),
      params_(params),
      behaviour_(shape, params.init_log_std),
      norms_{RunningMeanStd(shape.obs_dim), RunningMeanStd(shape.state_dim),
             RunningMeanStd(1), params.obs_clip},
      episode_return_(env.num_envs(), 0.0) {
  for (auto& p : behaviour_->parameters()) p.set_requires_grad(false);
}

void RolloutCollector::SyncBehaviour(ActorCritic& learner,
                                     const Normalizers& norms) {
  torch::NoGradGuard no_grad;
  const auto source = learner->parameters();
  auto target = behaviour_->parameters();
  for (size_t i = 0; i < source.size(); ++i) target[i].copy_(source[i]);
  norms_ = norms;
}

void RolloutCollector::ResetEpisodes(uint64_t seed) {
  env_.Reset(seed);
  std::fill(episode_return_.begin(), episode_return_.end(), 0.0);
}

void RolloutCollector::NormalizeInPlace(const torch::Tensor& rows,
                                        RunningMeanStd& stats,
                                        Moments* batch) const {
  float* data = rows.data_ptr<float>();
  const int count = static_cast<int>(rows.size(0));
  if (batch) {
    const Moments added = Moments::Of(data, count, stats.dim());
    stats.Merge(added);
    batch->Add(added);
  }
  stats.Normalize(data, count, static_cast<float>(params_.obs_clip));
}

void RolloutCollector::Values(const torch::Tensor& states, float* out) {
  const torch::Tensor value = behaviour_->Value(states).contiguous();
  const float* v = value.data_ptr<float>();
  for (int64_t i = 0; i < value.numel(); ++i)
    out[i] = params_.normalize_value ? norms_.value.Denormalize(v[i]) : v[i];
}

void RolloutCollector::Collect(uint64_t noise_seed, long index,
                               long behaviour_iteration, Rollout& out) {
  const int n = env_.num_envs(), horizon = params_.horizon;
  const int obs_dim = env_.obs_dim(), state_dim = env_.state_dim();
  const float scale = static_cast<float>(params_.reward_scale);
  torch::NoGradGuard no_grad;
  at::Generator noise = at::detail::createCPUGenerator(noise_seed);
  out.log_std.copy_(behaviour_->log_std());
  out.finished_returns.clear();
  out.env_metrics.clear();
  out.seconds_physics = out.seconds_inference = 0;
  out.index = index;
  out.obs_moments = out.state_moments = Moments();
  out.collected_at_iteration = behaviour_iteration;
  const torch::Tensor sigma = torch::exp(out.log_std);
  double reward_sum = 0;
  for (int t = 0; t < horizon; ++t) {
    common::Stopwatch watch;
    // Slices [t] of the [T, N, ...] storage are contiguous: write in place.
    torch::Tensor obs = out.obs[t], state = out.states[t];
    std::memcpy(obs.data_ptr<float>(), env_.obs(), sizeof(float) * n * obs_dim);
    std::memcpy(state.data_ptr<float>(), env_.state(),
                sizeof(float) * n * state_dim);
    NormalizeInPlace(obs, norms_.obs, &out.obs_moments);
    NormalizeInPlace(state, norms_.state, &out.state_moments);
    torch::Tensor mean = out.means[t], action = out.actions[t];
    mean.copy_(behaviour_->Mean(obs));
    action.copy_(mean + sigma * torch::randn(mean.sizes(), noise));
    out.log_probs[t].copy_(GaussianLogProb(mean, out.log_std, action));
    float* value = out.values[t].data_ptr<float>();
    Values(state, value);
    if (t > 0) {
      // V(s_t) is the next value of step t−1 where that step did not end.
      float* next = out.next_values[t - 1].data_ptr<float>();
      const uint8_t* ended = out.done[t - 1].data_ptr<uint8_t>();
      for (int i = 0; i < n; ++i)
        if (!ended[i]) next[i] = value[i];
    }
    out.seconds_inference += watch.Lap();

    env_.Step(action.data_ptr<float>());
    out.seconds_physics += watch.Lap();

    float* r = out.rewards[t].data_ptr<float>();
    uint8_t* term = out.terminated[t].data_ptr<uint8_t>();
    uint8_t* done = out.done[t].data_ptr<uint8_t>();
    float* next = out.next_values[t].data_ptr<float>();
    truncated_rows_.clear();
    for (int i = 0; i < n; ++i) {
      r[i] = env_.reward()[i] * scale;
      reward_sum += env_.reward()[i];
      term[i] = env_.terminated()[i];
      done[i] = env_.terminated()[i] || env_.truncated()[i];
      next[i] = 0;
      episode_return_[i] += env_.reward()[i];
      if (done[i]) {
        out.finished_returns.push_back(episode_return_[i]);
        episode_return_[i] = 0;
      }
      if (env_.truncated()[i] && !env_.terminated()[i])
        truncated_rows_.push_back(i);
    }
    if (!truncated_rows_.empty()) {
      // Timeout bootstrap: the value of the state the episode was cut at.
      const int k = static_cast<int>(truncated_rows_.size());
      final_states_.resize(static_cast<size_t>(k) * state_dim);
      for (int j = 0; j < k; ++j)
        std::memcpy(&final_states_[j * state_dim],
                    env_.final_state() + truncated_rows_[j] * state_dim,
                    sizeof(float) * state_dim);
      const torch::Tensor final_state = NormalizedRows(
          final_states_.data(), k, norms_.state, false, params_.obs_clip);
      std::vector<float> final_value(k);
      Values(final_state, final_value.data());
      for (int j = 0; j < k; ++j) next[truncated_rows_[j]] = final_value[j];
    }
    step_metrics_.clear();
    env_.StepMetrics(step_metrics_);
    if (out.env_metrics.empty())
      out.env_metrics = step_metrics_;
    else
      for (size_t m = 0; m < step_metrics_.size(); ++m)
        out.env_metrics[m].second += step_metrics_[m].second;
    out.seconds_inference += watch.Lap();
  }
  // Bootstrap the last step from the current states.
  const torch::Tensor state =
      NormalizedRows(env_.state(), n, norms_.state, false, params_.obs_clip);
  std::vector<float> value(n);
  Values(state, value.data());
  float* last = out.next_values[horizon - 1].data_ptr<float>();
  const uint8_t* ended = out.done[horizon - 1].data_ptr<uint8_t>();
  for (int i = 0; i < n; ++i)
    if (!ended[i]) last[i] = value[i];
  for (auto& [name, total] : out.env_metrics)
    if (name.rfind("episodes_", 0) != 0) total /= horizon;
  out.mean_reward = reward_sum / (double(n) * horizon);
  out.obs_stats = norms_.obs;
  out.state_stats = norms_.state;
}

}  // namespace t2m::rl
