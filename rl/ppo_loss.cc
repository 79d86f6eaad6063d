#include "rl/ppo_loss.h"

#include <torch/torch.h>

namespace t2m::rl {

torch::Tensor BehaviourWeights(const torch::Tensor& prox_log_prob,
                               const torch::Tensor& behaviour_log_prob) {
  return torch::exp(prox_log_prob.detach() - behaviour_log_prob.detach())
      .clamp_max(kMaxImportanceWeight);
}

torch::Tensor ClippedSurrogate(const torch::Tensor& log_prob,
                               const torch::Tensor& prox_log_prob,
                               const torch::Tensor& advantages, double clip,
                               const torch::Tensor& weights) {
  const auto ratio = torch::exp(log_prob - prox_log_prob);
  auto objective = torch::min(
      ratio * advantages, torch::clamp(ratio, 1 - clip, 1 + clip) * advantages);
  if (weights.defined()) objective = objective * weights;
  return -objective.mean();
}

}  // namespace t2m::rl
