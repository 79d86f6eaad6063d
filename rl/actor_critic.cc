#include "rl/actor_critic.h"
#include "common/math_constants.h"

#include <torch/nn/modules/activation.h>
#include <torch/nn/modules/linear.h>

#include <cmath>

namespace t2m::rl {
namespace {

torch::nn::Sequential Mlp(int in, const std::vector<int>& hidden, int out,
                          double last_gain) {
  torch::nn::Sequential net;
  int width = in;
  for (int h : hidden) {
    net->push_back(torch::nn::Linear(width, h));
    net->push_back(torch::nn::ELU());
    width = h;
  }
  torch::nn::Linear last(width, out);
  // Small last layer: initial actions near zero, initial values near zero.
  torch::NoGradGuard no_grad;
  last->weight.mul_(last_gain);
  last->bias.zero_();
  net->push_back(last);
  return net;
}

}  // namespace

ActorCriticImpl::ActorCriticImpl(const ActorCriticShape& shape,
                                 double init_log_std)
    : shape_(shape) {
  actor_ = register_module(
      "actor", Mlp(shape.obs_dim, shape.actor_hidden, shape.action_dim, 0.01));
  critic_ = register_module("critic",
                            Mlp(shape.state_dim, shape.critic_hidden, 1, 1.0));
  log_std_ = register_parameter("log_std",
                                torch::full({shape.action_dim}, init_log_std));
}

torch::Tensor GaussianLogProb(const torch::Tensor& mean,
                              const torch::Tensor& log_std,
                              const torch::Tensor& action) {
  const auto z = (action - mean) * torch::exp(-log_std);
  return (-0.5 * z * z - log_std - 0.5 * std::log(common::kTwoPi)).sum(-1);
}

torch::Tensor GaussianEntropy(const torch::Tensor& log_std) {
  return (log_std + 0.5 * (1.0 + std::log(common::kTwoPi))).sum(-1);
}

torch::Tensor GaussianKl(const torch::Tensor& mu0, const torch::Tensor& ls0,
                         const torch::Tensor& mu1, const torch::Tensor& ls1) {
  const auto var0 = torch::exp(2 * ls0), var1 = torch::exp(2 * ls1);
  return (ls1 - ls0 + (var0 + (mu0 - mu1).pow(2)) / (2 * var1) - 0.5).sum(-1);
}

}  // namespace t2m::rl
