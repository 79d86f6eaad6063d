// The batched env: determinism across thread counts, buffer sizes, NaN actions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/task/batched_env.h"
#include "tests/sim/task/quiet_params.h"

namespace t2m::sim {
namespace {

std::vector<float> Trajectory(int threads) {
  EnvParams p;  // randomization on: it must be seeded per env
  auto scene = std::make_shared<const Scene>(p.scene);
  BatchedEnv batch(scene, p, 6, threads, 42,
                   MakeBuiltinTactileEncoder("pooled", 8));
  std::vector<float> actions(6 * kNumHandJoints), out;
  for (int t = 0; t < 40; ++t) {
    for (size_t i = 0; i < actions.size(); ++i)
      actions[i] = static_cast<float>(std::sin(0.3 * t + 0.7 * i));
    batch.Step(actions.data());
    out.insert(out.end(), batch.buffers().obs.begin(),
               batch.buffers().obs.end());
    out.insert(out.end(), batch.buffers().reward.begin(),
               batch.buffers().reward.end());
  }
  return out;
}

TEST(BatchedEnv, SameSeedIsBitIdenticalForOneAndTwoThreads) {
  const auto one = Trajectory(1), two = Trajectory(2);
  ASSERT_EQ(one.size(), two.size());
  for (size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i], two[i]) << i;
}

TEST(BatchedEnv, LayoutAndBuffersHaveTheDocumentedSizes) {
  EnvParams p;
  auto scene = std::make_shared<const Scene>(p.scene);
  BatchedEnv batch(scene, p, 3, 1, 0, MakeBuiltinTactileEncoder("pooled", 8));
  const ObservationLayout& l = batch.layout();
  EXPECT_EQ(l.obs_dim, 3 * 22 + 15 + 3);  // q, q̇, q^d, pooled z, lid centre
  EXPECT_EQ(l.state_dim, l.obs_dim + 3 + 15 + 40 + 48 + 5);
  EXPECT_EQ(batch.buffers().obs.size(), 3u * l.obs_dim);
  EXPECT_EQ(batch.buffers().state.size(), 3u * l.state_dim);
}

TEST(BatchedEnv, NanActionsNeverCrashTheBatch) {
  EnvParams p = QuietParams();
  auto scene = std::make_shared<const Scene>(p.scene);
  BatchedEnv batch(scene, p, 2, 2, 0, MakeBuiltinTactileEncoder("pooled", 8));
  std::vector<float> actions(2 * kNumHandJoints, std::nanf(""));
  for (int t = 0; t < 5; ++t) batch.Step(actions.data());
  for (float v : batch.buffers().obs) ASSERT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace t2m::sim
