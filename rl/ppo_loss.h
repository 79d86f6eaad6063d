// The PPO policy loss, decoupled from the behaviour policy (Hilton et al.
// 2021, "Batch size-invariance for policy optimization"): the ratio is
// clipped around a proximal policy, and samples collected by an older
// behaviour policy are reweighted by π_prox/π_behaviour, truncated at
// kMaxImportanceWeight. When the proximal policy is the behaviour policy
// (no lag) this is the clipped surrogate of Schulman et al. 2017.
#ifndef T2M_RL_PPO_LOSS_H_
#define T2M_RL_PPO_LOSS_H_

#include <torch/types.h>

namespace t2m::rl {

// Variance bound on the behaviour correction (as V-trace's ρ̄); with one
// update of lag almost every weight is below it.
constexpr double kMaxImportanceWeight = 2.0;

// Per-sample weights π_prox/π_behaviour (no gradient), truncated.
torch::Tensor BehaviourWeights(const torch::Tensor& prox_log_prob,
                               const torch::Tensor& behaviour_log_prob);

// −mean(w · min(r·A, clip(r, 1±ε)·A)), r = π_θ/π_prox; `weights` may be
// undefined (all 1).
torch::Tensor ClippedSurrogate(const torch::Tensor& log_prob,
                               const torch::Tensor& prox_log_prob,
                               const torch::Tensor& advantages, double clip,
                               const torch::Tensor& weights = {});

}  // namespace t2m::rl

#endif  // T2M_RL_PPO_LOSS_H_
