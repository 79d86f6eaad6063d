#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "common/math_constants.h"
#include "rl/actor_critic.h"

namespace t2m::rl {
namespace {

TEST(Gaussian, LogProbAndEntropyMatchClosedForm) {
  const auto mean = torch::tensor({{0.5f, -1.0f}});
  const auto log_std = torch::tensor({std::log(0.5f), std::log(2.0f)});
  const auto action = torch::tensor({{1.0f, 1.0f}});
  double expected = 0;
  const double mu[2] = {0.5, -1.0}, sigma[2] = {0.5, 2.0}, a[2] = {1, 1};
  for (int i = 0; i < 2; ++i)
    expected += -0.5 * std::pow((a[i] - mu[i]) / sigma[i], 2) -
                std::log(sigma[i]) - 0.5 * std::log(common::kTwoPi);
  EXPECT_NEAR(GaussianLogProb(mean, log_std, action).item<double>(), expected,
              1e-5);
  const double entropy = 0.5 * std::log(common::kTwoPi * M_E * 0.25) +
                         0.5 * std::log(common::kTwoPi * M_E * 4);
  EXPECT_NEAR(GaussianEntropy(log_std).item<double>(), entropy, 1e-5);
  // KL of a distribution with itself is 0, and is positive otherwise.
  EXPECT_NEAR(GaussianKl(mean, log_std, mean, log_std).item<double>(), 0, 1e-6);
  // Closed form for 1-D: log(σ1/σ0) + (σ0² + (μ0−μ1)²)/(2σ1²) − 1/2.
  const auto kl =
      GaussianKl(torch::tensor({{0.0f}}), torch::tensor({0.0f}),
                 torch::tensor({{1.0f}}), torch::tensor({std::log(2.0f)}));
  EXPECT_NEAR(kl.item<double>(), std::log(2.0) + 2.0 / 8.0 - 0.5, 1e-5);
}

}  // namespace
}  // namespace t2m::rl
