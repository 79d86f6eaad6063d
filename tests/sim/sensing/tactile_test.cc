// Tactile features on constructed states and the nearest-guide search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/scene/scene.h"
#include "sim/sensing/kinematic_tactile.h"
#include "sim/sensing/tactile.h"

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

// The pruned nearest-guide search equals the brute-force minimum.
TEST(Tactile, NearestGuideSearchMatchesBruteForce) {
  const Scene scene(SceneParams{});
  const mjModel* m = scene.model();
  DataPtr d = MakeData(m);
  TactileReadings r;
  r.Resize(scene.taxels_per_finger());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    scene.Reset(m, d.get());
    for (int i = 0; i < kNumHandJoints; ++i)
      d->qpos[scene.index().joint_qpos[i]] =
          kHandJoints[i].lower +
          u(rng) * (kHandJoints[i].upper - kHandJoints[i].lower);
    d->qpos[scene.index().lid_qpos] = 6 * u(rng);
    mj_kinematics(m, d.get());
    ComputeTactile(scene, m, d.get(), 0.005, r);
    for (size_t t = 0; t < scene.index().taxel_site.size(); ++t) {
      double best = INFINITY;
      for (int g : scene.index().guide_site)
        best = std::min(
            best,
            PointBoxDistance(d->site_xpos + 3 * scene.index().taxel_site[t],
                             d->site_xpos + 3 * g, d->site_xmat + 9 * g,
                             m->site_size + 3 * g));
      ASSERT_EQ(r.distance[t], best) << trial << " " << t;
    }
  }
}

// The deploy node's estimate for a hand without the simulated taxels: from
// joint positions alone it must give what the sensors give on that state,
// and it must depend on the lid angle it assumes (square faces move).
TEST(KinematicTactile, MatchesTheSensorsOnTheSameStateAndFollowsTheLid) {
  SceneParams params;
  params.lid.shape = LidShape::kSquare;
  const Scene scene(params);
  const mjModel* m = scene.model();
  DataPtr d = MakeData(m);
  const int k = scene.taxels_per_finger();
  TactileReadings sensed, estimated, turned;
  sensed.Resize(k);
  estimated.Resize(k);
  turned.Resize(k);
  KinematicTactile kinematic(scene, 0.005);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  double largest_change = 0;
  for (int trial = 0; trial < 10; ++trial) {
    scene.Reset(m, d.get());
    JointValues q{};
    for (int i = 0; i < kNumHandJoints; ++i) {
      q[i] = kHandJoints[i].lower +
             u(rng) * (kHandJoints[i].upper - kHandJoints[i].lower);
      d->qpos[scene.index().joint_qpos[i]] = q[i];
    }
    const double lid = 0.3 * u(rng);
    d->qpos[scene.index().lid_qpos] = lid;
    mj_kinematics(m, d.get());
    ComputeTactile(scene, m, d.get(), 0.005, sensed);
    kinematic.Estimate(q, lid, estimated);
    for (size_t t = 0; t < sensed.distance.size(); ++t)
      ASSERT_EQ(estimated.distance[t], sensed.distance[t]) << trial << " " << t;
    kinematic.Estimate(q, lid + 0.4, turned);
    for (size_t t = 0; t < sensed.distance.size(); ++t)
      largest_change = std::max(
          largest_change, std::abs(turned.distance[t] - sensed.distance[t]));
  }
  EXPECT_GT(largest_change, 1e-3) << "the assumed lid angle is ignored";
}

}  // namespace
}  // namespace t2m::sim
