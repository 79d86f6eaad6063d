#include "optimization/grasp/grasp_ik.h"

#include <gtest/gtest.h>

#include "common/fingertip.h"
#include "sim/kinematics/grasp_pose.h"

namespace t2m::optimization {
namespace {

class GraspIkTest
    : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(GraspIkTest, PutsEveryPadOnTheRimWithinOneMillimetre) {
  sim::SceneParams sp;
  sp.lid.shape = sim::ParseLidShape(std::get<0>(GetParam()));
  sp.lid.radius = std::get<1>(GetParam());
  const sim::Scene scene(sp);
  sim::DataPtr data = sim::MakeData(scene.model());
  const GraspIkParams ik;
  const GraspTargets targets =
      RimGraspTargets(scene, sim::ContactAngles(scene), 0.0, ik);
  const GraspIkResult r =
      SolveGraspIk(scene, data.get(), targets, RestPose(scene), ik);
  EXPECT_LT(r.worst_error, 1e-3);
  // Recompute independently with forward kinematics.
  const auto tips = TipCenters(scene, data.get(), r.q);
  for (int f = 0; f < sim::kNumFingers; ++f) {
    double d2 = 0;
    for (int a = 0; a < 3; ++a)
      d2 += (tips[f][a] - targets[f].center[a]) *
            (tips[f][a] - targets[f].center[a]);
    EXPECT_LT(std::sqrt(d2), 1e-3) << "finger " << f;
    // The pad surface is squeezed into the rim by the requested depth.
    const double depth =
        scene.profile().SignedDistance(tips[f][0], tips[f][1]) -
        common::kFingertipRadius;
    EXPECT_NEAR(depth, ik.squeeze, 1e-3) << "finger " << f;
  }
  for (int j = 0; j < sim::kNumHandJoints; ++j) {
    EXPECT_GE(r.q[j], sim::kHandJoints[j].lower - 1e-9);
    EXPECT_LE(r.q[j], sim::kHandJoints[j].upper + 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, GraspIkTest,
    ::testing::Combine(::testing::ValuesIn(sim::LidShapeNames()),
                       ::testing::Values(0.030, 0.040, 0.045)));

TEST(GraspIk, InactiveFingersKeepTheirStartingPose) {
  const sim::Scene scene(sim::SceneParams{});
  sim::DataPtr data = sim::MakeData(scene.model());
  GraspTargets targets =
      RimGraspTargets(scene, sim::ContactAngles(scene), 0.0, {});
  for (int f = 1; f < sim::kNumFingers; ++f) targets[f].active = false;
  const sim::JointValues start = RestPose(scene);
  const GraspIkResult r = SolveGraspIk(scene, data.get(), targets, start);
  for (int j = 0; j < sim::kNumHandJoints; ++j) {
    if (sim::kHandJoints[j].finger != sim::Finger::kFirst) {
      EXPECT_EQ(r.q[j], start[j]);
    }
  }
  EXPECT_LT(r.pad_error[0], 1e-3);
}

}  // namespace
}  // namespace t2m::optimization
