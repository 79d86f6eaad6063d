#include "rl/tactile_pretraining.h"

#include <torch/torch.h>

#include <algorithm>
#include <cstdio>

namespace t2m::rl {

TactilePretrainResult PretrainTactileAutoencoder(const torch::Tensor& data,
                                                 const TactilePretrainParams& p,
                                                 TactileAutoencoder& model) {
  torch::manual_seed(p.seed);
  const int64_t n = data.size(0);
  const torch::Tensor order = torch::randperm(n, torch::kInt64);
  const int64_t n_test = std::max<int64_t>(1, n / 10);
  const torch::Tensor test = data.index_select(0, order.slice(0, 0, n_test));
  const torch::Tensor train = data.index_select(0, order.slice(0, n_test, n));
  model = TactileAutoencoder(int(data.size(1)), p.hidden, p.latent);
  torch::optim::Adam optimizer(model->parameters(), p.learning_rate);
  const int64_t m = train.size(0);
  for (int epoch = 0; epoch < p.epochs; ++epoch) {
    const torch::Tensor perm = torch::randperm(m, torch::kInt64);
    for (int64_t b = 0; b + p.minibatch <= m; b += p.minibatch) {
      const auto x = train.index_select(0, perm.slice(0, b, b + p.minibatch));
      const auto loss = torch::mse_loss(model->forward(x), x);
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
    }
  }
  torch::NoGradGuard no_grad;
  TactilePretrainResult r;
  r.samples = static_cast<int>(n);
  r.train_mse = torch::mse_loss(model->forward(train), train).item<double>();
  r.test_mse = torch::mse_loss(model->forward(test), test).item<double>();
  r.mean_predictor_mse =
      torch::mse_loss(train.mean(0, true).expand_as(test), test).item<double>();
  return r;
}

}  // namespace t2m::rl
