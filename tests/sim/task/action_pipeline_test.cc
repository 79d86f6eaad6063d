// The policy side shared by LidEnv and deploy: without randomization it is
// the ActionFilter; latency applies the previous action, a drop holds the
// targets, noise is reproducible from the stream and bounded by the clip.
#include "sim/task/action_pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace t2m::sim {
namespace {

struct Streams {
  std::mt19937_64 rng{5};
  std::normal_distribution<double> normal{0.0, 1.0};
};

RandomizationParams Off() {
  RandomizationParams r;
  r.action_noise = false;
  return r;
}

JointValues Start() {
  JointValues start{};
  for (int j = 0; j < kNumHandJoints; ++j)
    start[j] = 0.5 * (kHandJoints[j].lower + kHandJoints[j].upper);
  return start;
}

TEST(ActionPipeline, WithoutRandomizationItIsTheFilter) {
  const ControlParams c;
  ActionPipeline pipeline(c, Off());
  ActionFilter filter(c);
  pipeline.Reset(Start());
  filter.Reset(Start());
  Streams s;
  const std::mt19937_64 before = s.rng;
  double a[kNumHandJoints];
  for (int t = 0; t < 10; ++t) {
    for (int j = 0; j < kNumHandJoints; ++j) a[j] = std::sin(0.3 * t + j);
    EXPECT_EQ(pipeline.Apply(a, s.rng, s.normal), filter.Apply(a));
  }
  EXPECT_EQ(s.rng, before);  // nothing drawn
}

TEST(ActionPipeline, LatencyAppliesThePreviousActionAndADropHolds) {
  const ControlParams c;
  RandomizationParams late = Off();
  late.action_latency = 1.0;  // every step but the first is late
  ActionPipeline pipeline(c, late);
  pipeline.Reset(Start());
  Streams s;
  double one[kNumHandJoints], two[kNumHandJoints];
  for (int j = 0; j < kNumHandJoints; ++j) one[j] = 1, two[j] = -1;
  const JointValues first = pipeline.Apply(one, s.rng, s.normal);
  ActionFilter filter(c);
  filter.Reset(Start());
  EXPECT_EQ(first, filter.Apply(one));
  // The second step applies `one` again, not `two`.
  EXPECT_EQ(pipeline.Apply(two, s.rng, s.normal), filter.Apply(one));

  RandomizationParams drop = Off();
  drop.action_drop = 1.0;
  ActionPipeline dropping(c, drop);
  dropping.Reset(Start());
  EXPECT_EQ(dropping.Apply(one, s.rng, s.normal), Start());
}

TEST(ActionPipeline, NoiseIsReproducibleAndMovesTheTargets) {
  const ControlParams c;
  RandomizationParams noisy = Off();
  noisy.action_noise = true;
  noisy.action_noise_std = 0.2;
  ActionPipeline a(c, noisy), b(c, noisy), quiet(c, Off());
  a.Reset(Start());
  b.Reset(Start());
  quiet.Reset(Start());
  Streams sa, sb, sq;
  double zero[kNumHandJoints] = {};
  double largest = 0;
  for (int t = 0; t < 5; ++t) {
    const JointValues ta = a.Apply(zero, sa.rng, sa.normal);
    EXPECT_EQ(ta, b.Apply(zero, sb.rng, sb.normal));
    const JointValues tq = quiet.Apply(zero, sq.rng, sq.normal);
    for (int j = 0; j < kNumHandJoints; ++j)
      largest = std::max(largest, std::abs(ta[j] - tq[j]));
  }
  EXPECT_GT(largest, 1e-3);
  // Five steps of noise clipped to ±1 move a target at most 5 × scale.
  EXPECT_LE(largest, 5 * c.action_scale + 1e-12);
}

}  // namespace
}  // namespace t2m::sim
