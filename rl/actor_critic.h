// Asymmetric actor-critic: a Gaussian policy (ELU MLP for the mean,
// state-independent log-std) on the actor observation, and a separate ELU
// MLP value function on the privileged critic state.
#ifndef T2M_RL_ACTOR_CRITIC_H_
#define T2M_RL_ACTOR_CRITIC_H_

#include <torch/nn/module.h>
#include <torch/nn/modules/container/sequential.h>

#include <vector>

namespace t2m::rl {

struct ActorCriticShape {
  int obs_dim = 0, state_dim = 0, action_dim = 0;
  std::vector<int> actor_hidden, critic_hidden;
};

class ActorCriticImpl : public torch::nn::Module {
 public:
  ActorCriticImpl(const ActorCriticShape& shape, double init_log_std);
  torch::Tensor Mean(const torch::Tensor& obs) { return actor_->forward(obs); }
  torch::Tensor Value(const torch::Tensor& state) {
    return critic_->forward(state).squeeze(-1);
  }
  const torch::Tensor& log_std() const { return log_std_; }
  const ActorCriticShape& shape() const { return shape_; }

 private:
  ActorCriticShape shape_;
  torch::nn::Sequential actor_{nullptr}, critic_{nullptr};
  torch::Tensor log_std_;
};
TORCH_MODULE(ActorCritic);

// Diagonal Gaussian: log N(a | μ, σ) summed over action dims, and entropy.
torch::Tensor GaussianLogProb(const torch::Tensor& mean,
                              const torch::Tensor& log_std,
                              const torch::Tensor& action);
torch::Tensor GaussianEntropy(const torch::Tensor& log_std);
// KL(old ‖ new) per sample, summed over dims.
torch::Tensor GaussianKl(const torch::Tensor& mean_old,
                         const torch::Tensor& log_std_old,
                         const torch::Tensor& mean_new,
                         const torch::Tensor& log_std_new);

}  // namespace t2m::rl

#endif  // T2M_RL_ACTOR_CRITIC_H_
