// Every fingertip pad can reach the lid rim of the smallest and the largest
// supported lid (damped least-squares IK on MuJoCo Jacobians).
#include <gtest/gtest.h>

#include "sim/kinematics/finger_ik.h"
#include "sim/kinematics/grasp_pose.h"

namespace t2m::sim {
namespace {

class Reachability
    : public ::testing::TestWithParam<std::tuple<LidShape, double>> {};

TEST_P(Reachability, EveryPadReachesTheRim) {
  SceneParams p;
  p.lid.shape = std::get<0>(GetParam());
  p.lid.radius = std::get<1>(GetParam());
  const Scene scene(p);
  DataPtr d = MakeData(scene.model());
  for (int f = 0; f < kNumFingers; ++f) {
    scene.Reset(scene.model(), d.get());
    const auto finger = static_cast<Finger>(f);
    GraspParams grasp;
    const auto target = GraspTarget(scene, finger, grasp, 0.0);
    const FingerIkResult r = SolveFingerIk(scene, d.get(), finger, target);
    EXPECT_LT(r.error, 0.003) << FingerCode(finger);
    // The pad really is on the rim: signed distance in the lid frame.
    const double* pad = d->site_xpos + 3 * scene.index().pad_site[f];
    EXPECT_LT(std::abs(scene.profile().SignedDistance(pad[0], pad[1])), 0.003)
        << FingerCode(finger);
  }
}

INSTANTIATE_TEST_SUITE_P(SmallAndLarge, Reachability,
                         ::testing::Combine(::testing::ValuesIn(AllLidShapes()),
                                            ::testing::Values(0.030, 0.045)));

TEST(GraspPose, PadsSitNearTheRimWithoutDeepPenetration) {
  for (double radius : {0.030, 0.040, 0.045}) {
    SceneParams p;
    p.lid.radius = radius;
    const Scene scene(p);
    DataPtr d = MakeData(scene.model());
    double worst = 0;
    const auto q = SolveGraspPose(scene, d.get(), GraspParams{}, &worst);
    // Two-point IK (pad flat against the side) is a compromise: within 1 cm.
    EXPECT_LT(worst, 0.010) << radius;
    for (int i = 0; i < kNumHandJoints; ++i) {
      EXPECT_GE(q[i], kHandJoints[i].lower);
      EXPECT_LE(q[i], kHandJoints[i].upper);
    }
  }
}

}  // namespace
}  // namespace t2m::sim
