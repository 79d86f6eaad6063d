// Reward terms and variants on constructed states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/math_constants.h"
#include "sim/task/reward.h"
#include "sim/task/reward_terms.h"

namespace t2m::sim {
namespace {

TEST(Rewards, ContactReleaseCountsOnlyReleases) {
  std::array<bool, kNumFingers> was{true, true, false, false, true};
  std::array<bool, kNumFingers> is{false, true, true, false, false};
  EXPECT_EQ(ContactReleaseReward(was, is), 2.0);  // FF and TH released
  EXPECT_EQ(ContactReleaseReward(is, is), 0.0);
}

TEST(Rewards, RotationFollowsTheSignOfLidDelta) {
  const FingerValues g{0.5, 0.5, 0, 0, 1.0};
  EXPECT_NEAR(RotationReward(g, 0.01), 0.02, 1e-12);
  EXPECT_NEAR(RotationReward(g, -0.01), -0.02, 1e-12);
  EXPECT_EQ(RotationReward(FingerValues{}, 0.01), 0.0);
  EXPECT_NEAR(ContactPressureReward(g), 2.0, 1e-12);
}

TEST(Rewards, GaitingRewardsTipsMovingInTheOpeningDirection) {
  const FingerValues g{0.4, 0, 0, 0, 0};
  FingerPoints p{}, v{};
  p[0] = {0.04, 0, 0};  // tip on the +x side of the lid
  v[0] = {0, 0.1, 0};   // moving +y: counter-clockwise about +z = opening
  EXPECT_NEAR(GaitingReward(g, p, v, {0, 0, 1}), +0.4, 1e-12);
  v[0] = {0, -0.1, 0};  // clockwise: closing
  EXPECT_NEAR(GaitingReward(g, p, v, {0, 0, 1}), -0.4, 1e-12);
  v[0] = {0, 0, 0};
  EXPECT_EQ(GaitingReward(g, p, v, {0, 0, 1}), 0.0);
}

TEST(Rewards, PenaltiesHaveTheRightSigns) {
  EXPECT_NEAR(AngleDirectionPenalty({0, 0, 1}, {0, 0, 1}), 0.0, 1e-12);
  EXPECT_NEAR(AngleDirectionPenalty({1, 0, 0}, {0, 0, 1}), -common::kPi / 2,
              1e-12);
  const double a[3] = {1, -2, 0.5};
  EXPECT_NEAR(ActionPenalty(a, 3), -5.25, 1e-12);
  const double tau[2] = {1.0, -2.0}, dq[2] = {0.1, 0.1};
  EXPECT_NEAR(WorkPenalty(tau, dq, 2), -0.3, 1e-12);
}

TEST(Rewards, BaselineTermsMatchTheBaselineCode) {
  EXPECT_NEAR(BaselineTwistReward(0.01), 5.0, 1e-12);
  EXPECT_NEAR(BaselineTwistReward(0.5), 10.0, 1e-12);  // clamped at 0.02
  EXPECT_NEAR(BaselineFingertipDistanceReward({0, 0, 0, 0, 0}), 5 * 2.0, 1e-12);
  EXPECT_NEAR(BaselineFingertipDistanceReward({0.1, 0.1, 0.1, 0.1, 0.1}),
              5 * 0.1 / 0.23, 1e-12);
}

TEST(Rewards, VariantsSelectTheirTerms) {
  RewardInputs in;
  const double zeros[kNumHandJoints] = {};
  in.action = in.torque = in.joint_delta = in.joint_velocity = zeros;
  in.grasp_quality = {1, 1, 0, 0, 0};
  in.was_in_contact = {false, false, true, false, false};
  in.lid_delta = 0.01;
  RewardWeights w;
  RewardBreakdown out;
  ComputeReward(w, in, out);  // tac2motion: 8·2 + 2·1 + 850·0.02
  EXPECT_NEAR(out.total, 16 + 2 + 17, 1e-9);
  w.variant = RewardVariant::kCprRr;
  ComputeReward(w, in, out);
  EXPECT_NEAR(out.total, 16 + 17, 1e-9);
  w.variant = RewardVariant::kCrrRr;
  ComputeReward(w, in, out);
  EXPECT_NEAR(out.total, 2 + 17, 1e-9);
  w.variant = RewardVariant::kBaseline;
  in.tip_distance = {1, 1, 1, 1, 1};
  ComputeReward(w, in, out);
  EXPECT_NEAR(out.weighted[kTermBaselineTwist], 5.0, 1e-9);
  EXPECT_EQ(out.weighted[kTermContactPressure], 0.0);
}

}  // namespace
}  // namespace t2m::sim
