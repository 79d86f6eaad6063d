// Reward terms and tactile features on constructed states.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/reward.h"
#include "sim/reward_terms.h"
#include "sim/tactile.h"

namespace t2m::sim {
namespace {

TEST(Tactile, PenetrationIsOneOnAGuideAndZeroAtEpsilon) {
  const double eps = 0.005;
  EXPECT_DOUBLE_EQ(Penetration(0.0, eps), 1.0);
  EXPECT_DOUBLE_EQ(Penetration(eps, eps), 0.0);
  EXPECT_DOUBLE_EQ(Penetration(0.02, eps), 0.0);
  EXPECT_NEAR(Penetration(0.25 * eps, eps), 0.75, 1e-12);
}

TEST(Tactile, GraspQualityAveragesTaxelsAndFlagsContact) {
  TactileReadings r;
  r.Resize(4);
  for (double& d : r.distance) d = 0.1;  // all far
  r.distance[0] = 0.0;                   // FF taxel 0 on a guide
  r.distance[1] = 0.0025;                // FF taxel 1 half way
  TactileFromDistances(0.005, r);
  EXPECT_NEAR(r.grasp_quality[0], (1.0 + 0.5) / 4, 1e-12);
  EXPECT_TRUE(r.in_contact[0]);
  for (int f = 1; f < kNumFingers; ++f) {
    EXPECT_EQ(r.grasp_quality[f], 0.0);
    EXPECT_FALSE(r.in_contact[f]);
  }
  EXPECT_DOUBLE_EQ(r.MaxDistance(), 0.1);
}

TEST(Tactile, PointBoxDistanceMeasuresToTheSurface) {
  const double c[3] = {0, 0, 0}, half[3] = {0.01, 0.02, 0.03};
  const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double inside[3] = {0.005, 0, 0}, face[3] = {0.02, 0, 0},
               corner[3] = {0.02, 0.03, 0};
  EXPECT_EQ(PointBoxDistance(inside, c, identity, half), 0.0);
  EXPECT_NEAR(PointBoxDistance(face, c, identity, half), 0.01, 1e-12);
  EXPECT_NEAR(PointBoxDistance(corner, c, identity, half),
              std::hypot(0.01, 0.01), 1e-12);
  // Rotated 90° about z: the box's x half-size now lies along world y.
  const double rz[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
  const double on_y[3] = {0, 0.02, 0};
  EXPECT_NEAR(PointBoxDistance(on_y, c, rz, half), 0.01, 1e-12);
}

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
  EXPECT_NEAR(AngleDirectionPenalty({1, 0, 0}, {0, 0, 1}), -M_PI / 2, 1e-12);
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
