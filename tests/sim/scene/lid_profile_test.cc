#include "sim/scene/lid_profile.h"
#include "common/math_constants.h"

#include <gtest/gtest.h>

#include <cmath>

namespace t2m::sim {
namespace {

using common::kPi;

TEST(LidProfile, PerimeterMatchesClosedForm) {
  EXPECT_NEAR(LidProfile(LidShape::kCylinder, 0.04).Perimeter(), 2 * kPi * 0.04,
              1e-12);
  EXPECT_NEAR(LidProfile(LidShape::kSquare, 0.04).Perimeter(), 8 * 0.04, 1e-12);
  // Hexagon with inscribed radius r has side 2r·tan(30°).
  EXPECT_NEAR(LidProfile(LidShape::kHexagon, 0.04).Perimeter(),
              12 * 0.04 * std::tan(kPi / 6), 1e-12);
}

TEST(LidProfile, RimPointsLieOnTheRim) {
  for (LidShape shape : AllLidShapes()) {
    const LidProfile profile(shape, 0.035);
    for (int i = 0; i < 50; ++i) {
      const RimPoint arc = profile.PointAtArc(i * profile.Perimeter() / 50);
      EXPECT_NEAR(profile.SignedDistance(arc.position[0], arc.position[1]), 0,
                  1e-9);
      const RimPoint ray = profile.PointAtAngle(-3 + 0.12 * i);
      EXPECT_NEAR(profile.SignedDistance(ray.position[0], ray.position[1]), 0,
                  1e-9);
      // The tangent is the normal turned +90°: counter-clockwise.
      EXPECT_NEAR(arc.tangent[0], -arc.normal[1], 1e-12);
      EXPECT_NEAR(arc.tangent[1], arc.normal[0], 1e-12);
    }
  }
}

TEST(LidProfile, SignedDistanceSigns) {
  const LidProfile square(LidShape::kSquare, 0.04);
  EXPECT_NEAR(square.SignedDistance(0, 0), -0.04, 1e-12);
  EXPECT_NEAR(square.SignedDistance(0.05, 0), 0.01, 1e-12);
  // Beyond a corner the distance is to the corner.
  EXPECT_NEAR(square.SignedDistance(0.05, 0.05), std::hypot(0.01, 0.01), 1e-12);
  const LidProfile hexagon(LidShape::kHexagon, 0.04);
  EXPECT_EQ(hexagon.Corners().size(), 6u);
  const auto c = hexagon.Corners()[0];
  EXPECT_NEAR(std::hypot(c[0], c[1]), 0.04 / std::cos(kPi / 6), 1e-12);
}

}  // namespace
}  // namespace t2m::sim
