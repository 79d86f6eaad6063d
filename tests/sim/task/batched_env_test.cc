// The batched env: determinism across thread counts, buffer sizes, NaN actions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/batched_env.h"
#include "tests/sim/task/quiet_params.h"

namespace t2m::sim {
namespace {

std::vector<float> Trajectory(int threads) {
  EnvParams p;  // randomization on: it must be seeded per env
  auto scene = std::make_shared<const Scene>(p.scene);
  BatchedEnv batch(scene, p, 6, threads, 42, MakeTactileEncoder("pooled", 8));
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
  BatchedEnv batch(scene, p, 3, 1, 0, MakeTactileEncoder("pooled", 8));
  const ObservationLayout& l = batch.layout();
  EXPECT_EQ(l.obs_dim, 3 * 22 + 15 + 3);  // q, q̇, q^d, pooled z, lid centre
  EXPECT_EQ(l.state_dim, l.obs_dim + 3 + 15 + 40 + 48 + 5);
  EXPECT_EQ(batch.buffers().obs.size(), 3u * l.obs_dim);
  EXPECT_EQ(batch.buffers().state.size(), 3u * l.state_dim);
}

TEST(BatchedEnv, EpisodesDrawTheirLidFromTheVariantsDeterministically) {
  EnvParams p = QuietParams();
  p.randomization.lid_shapes = {LidShape::kCylinder, LidShape::kSquare};
  p.randomization.lid_radius = true;
  p.randomization.lid_radius_min = 0.035;
  p.randomization.lid_radius_max = 0.042;
  p.randomization.lid_radius_count = 2;
  p.control.episode_seconds =
      2 * p.PolicyDt();  // a new episode (and draw) every 2 steps
  auto scene = std::make_shared<const Scene>(p.scene);
  auto run = [&] {
    BatchedEnv batch(scene, p, 4, 2, 7, MakeTactileEncoder("pooled", 8));
    EXPECT_EQ(batch.lid_variants().size(), 4u);
    EXPECT_EQ(batch.lid_variants()[3].Name(), "square 42.0 mm");
    std::vector<int> drawn;
    std::vector<int> seen(4, 0);
    std::vector<float> actions(4 * kNumHandJoints, 0.1f);
    for (int t = 0; t < 24; ++t) {
      for (int i = 0; i < batch.size(); ++i) {
        const int v = batch.lid_variant(i);
        drawn.push_back(v);
        ++seen[v];
        // The active env really is that lid.
        const LidParams& lid = batch.env(i).scene().params().lid;
        EXPECT_EQ(lid.shape, batch.lid_variants()[v].shape);
        EXPECT_DOUBLE_EQ(lid.radius, batch.lid_variants()[v].radius);
      }
      batch.Step(actions.data());
      for (float x : batch.buffers().obs) EXPECT_TRUE(std::isfinite(x));
    }
    for (int v = 0; v < 4; ++v) EXPECT_GT(seen[v], 0) << v;
    return drawn;
  };
  EXPECT_EQ(run(), run());
}

TEST(BatchedEnv, NanActionsNeverCrashTheBatch) {
  EnvParams p = QuietParams();
  auto scene = std::make_shared<const Scene>(p.scene);
  BatchedEnv batch(scene, p, 2, 2, 0, MakeTactileEncoder("pooled", 8));
  std::vector<float> actions(2 * kNumHandJoints, std::nanf(""));
  for (int t = 0; t < 5; ++t) batch.Step(actions.data());
  for (float v : batch.buffers().obs) ASSERT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace t2m::sim
