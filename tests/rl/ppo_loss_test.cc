// The decoupled clipped surrogate: values by hand, where the clip stops the
// gradient, and the truncated behaviour weights.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "rl/ppo_loss.h"

namespace t2m::rl {
namespace {

TEST(PpoLoss, MatchesTheClippedSurrogateByHand) {
  // Ratios 1.5, 1.0, 0.5 (log-prob differences), advantages +1, −2, +1.
  const auto prox = torch::zeros({3});
  const auto log_prob = torch::tensor({std::log(1.5f), 0.0f, std::log(0.5f)});
  const auto adv = torch::tensor({1.0f, -2.0f, 1.0f});
  // min(1.5·1, 1.2·1) = 1.2; min(−2, −2) = −2; min(0.5, 0.8) = 0.5.
  const double expected = -(1.2 - 2.0 + 0.5) / 3;
  EXPECT_NEAR(ClippedSurrogate(log_prob, prox, adv, 0.2).item<double>(),
              expected, 1e-6);
  const auto w = torch::tensor({2.0f, 1.0f, 0.5f});
  EXPECT_NEAR(ClippedSurrogate(log_prob, prox, adv, 0.2, w).item<double>(),
              -(2.0 * 1.2 - 2.0 + 0.5 * 0.5) / 3, 1e-6);
  EXPECT_NEAR(ClippedSurrogate(log_prob, prox, adv, 0.2, torch::ones({3}))
                  .item<double>(),
              expected, 1e-6);
}

TEST(PpoLoss, TheClipStopsTheGradientOnlyInTheAdvantagesDirection) {
  // Ratio 1.5 beyond the clip: no gradient with A > 0 (already gained),
  // the full gradient with A < 0 (the pessimistic side).
  for (float a : {1.0f, -1.0f}) {
    auto log_prob = torch::tensor({std::log(1.5f)}).requires_grad_(true);
    ClippedSurrogate(log_prob, torch::zeros({1}), torch::tensor({a}), 0.2)
        .backward();
    const double g = log_prob.grad().item<double>();
    if (a > 0)
      EXPECT_EQ(g, 0.0);
    else
      EXPECT_NEAR(g, 1.5, 1e-5);  // d/dlogp of −(r·A) = −r·A = 1.5
  }
}

TEST(PpoLoss, BehaviourWeightsAreTruncatedRatiosWithoutGradient) {
  auto prox = torch::tensor({0.0f, std::log(1.5f), std::log(5.0f)})
                  .requires_grad_(true);
  const auto w = BehaviourWeights(prox, torch::zeros({3}));
  EXPECT_FALSE(w.requires_grad());
  EXPECT_NEAR(w[0].item<double>(), 1.0, 1e-6);
  EXPECT_NEAR(w[1].item<double>(), 1.5, 1e-6);
  EXPECT_NEAR(w[2].item<double>(), kMaxImportanceWeight, 1e-6);
}

}  // namespace
}  // namespace t2m::rl
