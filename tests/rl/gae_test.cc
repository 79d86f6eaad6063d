#include "rl/gae.h"

#include <gtest/gtest.h>

namespace t2m::rl {
namespace {

// One env, three steps, γ = 0.9, λ = 0.5, computed by hand.
TEST(Gae, MatchesAHandComputedExample) {
  const float r[3] = {1, 2, 3}, v[3] = {0.5f, 1.0f, 1.5f},
              next[3] = {1.0f, 1.5f, 2.0f};
  const uint8_t term[3] = {0, 0, 0}, done[3] = {0, 0, 0};
  float adv[3], ret[3];
  ComputeGae(3, 1, r, v, next, term, done, 0.9f, 0.5f, adv, ret);
  const float d2 = 3 + 0.9f * 2.0f - 1.5f;  // 3.3
  const float d1 = 2 + 0.9f * 1.5f - 1.0f;  // 2.35
  const float d0 = 1 + 0.9f * 1.0f - 0.5f;  // 1.4
  EXPECT_NEAR(adv[2], d2, 1e-6);
  EXPECT_NEAR(adv[1], d1 + 0.45f * d2, 1e-6);
  EXPECT_NEAR(adv[0], d0 + 0.45f * (d1 + 0.45f * d2), 1e-6);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ret[i], adv[i] + v[i], 1e-6);
}

// A termination cuts the bootstrap; a timeout keeps it but stops the carry.
TEST(Gae, TerminationAndTimeout) {
  const float r[2] = {1, 1}, v[2] = {0, 0}, next[2] = {5, 5};
  const uint8_t term[2] = {1, 0}, done[2] = {1, 1};
  float adv[2], ret[2];
  ComputeGae(2, 1, r, v, next, term, done, 0.9f, 0.95f, adv, ret);
  EXPECT_NEAR(adv[0], 1.0f, 1e-6);             // terminated: no V(next)
  EXPECT_NEAR(adv[1], 1.0f + 0.9f * 5, 1e-6);  // timeout: bootstrapped
  // Two envs are independent (time-major layout).
  const float r2[4] = {1, 0, 1, 0}, v2[4] = {0, 0, 0, 0}, n2[4] = {0, 0, 0, 0};
  const uint8_t z[4] = {0, 0, 0, 0};
  float a2[4], ret2[4];
  ComputeGae(2, 2, r2, v2, n2, z, z, 1.0f, 1.0f, a2, ret2);
  EXPECT_NEAR(a2[0], 2.0f, 1e-6);
  EXPECT_NEAR(a2[1], 0.0f, 1e-6);
}

}  // namespace
}  // namespace t2m::rl
