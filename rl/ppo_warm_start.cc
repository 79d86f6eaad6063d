// PpoTrainer::WarmStart: behaviour cloning before PPO (issue: hybrid
// pipeline). The actor's mean is regressed onto the demo actions and the
// critic onto the demos' discounted returns, both through the same
// normalizers PPO then keeps updating.
#include <torch/nn/functional/loss.h>
#include <torch/nn/utils/clip_grad.h>
#include <torch/optim/adam.h>

#include "rl/ppo_trainer.h"

namespace t2m::rl {

WarmStartStats PpoTrainer::WarmStart(const DemoDataset& demos) {
  WarmStartStats stats;
  const int n = demos.size();
  stats.samples = n;
  stats.episodes = demos.episodes;
  norms_.obs.Update(demos.obs.contiguous().data_ptr<float>(), n);
  norms_.state.Update(demos.states.contiguous().data_ptr<float>(), n);
  torch::Tensor returns = demos.returns.clone();
  if (params_.normalize_value) {
    norms_.value.Update(returns.data_ptr<float>(), n);
    float* r = returns.data_ptr<float>();
    for (int i = 0; i < n; ++i) r[i] = norms_.value.NormalizeOne(r[i]);
  }
  const torch::Tensor obs =
      NormalizedRows(demos.obs.contiguous().data_ptr<float>(), n, norms_.obs,
                     false, params_.obs_clip);
  const torch::Tensor states =
      NormalizedRows(demos.states.contiguous().data_ptr<float>(), n,
                     norms_.state, false, params_.obs_clip);
  auto evaluate = [&](double* actor, double* critic) {
    torch::NoGradGuard no_grad;
    *actor = torch::mse_loss(model_->Mean(obs), demos.actions).item<double>();
    *critic = torch::mse_loss(model_->Value(states), returns).item<double>();
  };
  evaluate(&stats.actor_mse_before, &stats.critic_mse_before);
  // Its own optimizer: PPO's Adam starts from clean moments afterwards.
  torch::optim::Adam adam(model_->parameters(),
                          torch::optim::AdamOptions(params_.learning_rate));
  torch::manual_seed(params_.seed * 104729ull);
  const int batch = std::min(params_.warm_start_batch, n);
  for (int epoch = 0; epoch < params_.warm_start_epochs; ++epoch) {
    const torch::Tensor order = torch::randperm(n, torch::kInt64);
    for (int begin = 0; begin + batch <= n; begin += batch) {
      const auto idx = order.slice(0, begin, begin + batch);
      const auto loss =
          torch::mse_loss(model_->Mean(obs.index_select(0, idx)),
                          demos.actions.index_select(0, idx)) +
          0.5 * params_.critic_coef *
              torch::mse_loss(model_->Value(states.index_select(0, idx)),
                              returns.index_select(0, idx));
      adam.zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(model_->parameters(),
                                        params_.grad_norm);
      adam.step();
      ++stats.gradient_steps;
    }
  }
  evaluate(&stats.actor_mse_after, &stats.critic_mse_after);
  if (params_.bc_weight > 0) demos_ = demos;
  return stats;
}

}  // namespace t2m::rl
