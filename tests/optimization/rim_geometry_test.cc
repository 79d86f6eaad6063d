#include "optimization/gait/rim_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace t2m::optimization {
namespace {

TEST(RimGeometry, ContactDerivativeMatchesFiniteDifferences) {
  for (auto shape : sim::AllLidShapes()) {
    const sim::LidProfile profile(shape, 0.04);
    for (double psi : {0.1, 0.6, 1.9, -0.4}) {  // away from polygon corners
      const double h = 1e-6;
      const RimContact c = RimContactAt(profile, psi, 0.005);
      const RimContact plus = RimContactAt(profile, psi + h, 0.005);
      const RimContact minus = RimContactAt(profile, psi - h, 0.005);
      for (int a = 0; a < 2; ++a)
        EXPECT_NEAR(c.dpoint[a], (plus.point[a] - minus.point[a]) / (2 * h),
                    1e-6)
            << sim::LidShapeName(shape) << " psi " << psi;
      // The point lies `offset` outside the rim.
      EXPECT_NEAR(profile.SignedDistance(c.point[0], c.point[1]), 0.005, 1e-9);
    }
  }
}

TEST(RimGeometry, SupportDistanceAndGradient) {
  const sim::LidProfile circle(sim::LidShape::kCylinder, 0.04);
  Vec2 g;
  EXPECT_NEAR(SupportDistance(circle, {0.05, 0.0}, &g), 0.01, 1e-12);
  EXPECT_NEAR(g[0], 1.0, 1e-12);
  const sim::LidProfile hexagon(sim::LidShape::kHexagon, 0.04);
  const Vec2 p = {0.03, 0.045};
  const double h = 1e-7;
  SupportDistance(hexagon, p, &g);
  for (int a = 0; a < 2; ++a) {
    Vec2 pp = p, pm = p;
    pp[a] += h;
    pm[a] -= h;
    EXPECT_NEAR(
        g[a],
        (SupportDistance(hexagon, pp) - SupportDistance(hexagon, pm)) / (2 * h),
        1e-6);
  }
  // On a face it is the exact distance.
  EXPECT_NEAR(SupportDistance(hexagon, {0.047, 0.0}), 0.007, 1e-12);
}

TEST(RimGeometry, RotationDerivative) {
  const Vec2 v = {0.3, -0.7};
  const double h = 1e-6;
  const Vec2 d = RotateDerivative(0.8, v);
  for (int a = 0; a < 2; ++a)
    EXPECT_NEAR(d[a], (Rotate(0.8 + h, v)[a] - Rotate(0.8 - h, v)[a]) / (2 * h),
                1e-8);
}

}  // namespace
}  // namespace t2m::optimization
