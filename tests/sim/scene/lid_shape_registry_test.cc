// Every registered lid shape has all its pieces (as crocoddyl's factory
// tests): a name that round-trips, a rim profile, MJCF geometry that is the
// profile (rays from outside hit the compiled geom where the profile says),
// guides on the rim, an SR time limit and a default config of its own.
#include "sim/scene/lid_shape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>

#include "sim/scene/lid_profile.h"
#include "sim/scene/scene.h"

namespace t2m::sim {
namespace {

// Distance along the ray to geom g alone (-1 when it misses).
double RayToGeom(const mjModel* m, const mjData* d, int g, const mjtNum* start,
                 const mjtNum* direction) {
  if (m->geom_type[g] == mjGEOM_MESH)
    return mj_rayMesh(m, d, g, start, direction);
  return mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g,
                     m->geom_size + 3 * g, start, direction, m->geom_type[g]);
}

class LidShapeRegistryTest : public ::testing::TestWithParam<LidShapeSpec> {};

TEST_P(LidShapeRegistryTest, NameRoundTripsAndFactsAreSane) {
  const LidShapeSpec& spec = GetParam();
  EXPECT_EQ(ParseLidShape(spec.name), spec.shape);
  EXPECT_EQ(LidShapeName(spec.shape), spec.name);
  EXPECT_EQ(&SpecOf(spec.shape), &FindLidShape(spec.name));
  EXPECT_TRUE(spec.sides == 0 || spec.sides >= 3) << spec.sides;
  EXPECT_GT(spec.success_time_limit, 0);
  EXPECT_LE(spec.success_time_limit, 60);
  ASSERT_NE(spec.build_geometry, nullptr);
  EXPECT_TRUE(std::filesystem::is_regular_file(std::string(T2M_SOURCE_DIR) +
                                               "/" + spec.default_config))
      << spec.default_config;
}

TEST_P(LidShapeRegistryTest, CompiledGeometryIsTheProfile) {
  const LidShapeSpec& spec = GetParam();
  for (double radius : {kMinLidRadius, 0.04, kMaxLidRadius}) {
    SceneParams p;
    p.lid.shape = spec.shape;
    p.lid.radius = radius;
    const Scene scene(p);
    const mjModel* m = scene.model();
    DataPtr d = MakeData(m);
    scene.Reset(m, d.get());
    const LidProfile& profile = scene.profile();
    EXPECT_EQ(profile.num_sides(), spec.sides);
    const double* center = d->xpos + 3 * scene.index().lid_body;
    const double lid_angle = scene.LidAngle(d.get());
    // Rays at the lid's mid-height from 0.2 m out, towards the axis.
    for (int i = 0; i < 24; ++i) {
      const double a = 0.2618 * i + 0.05;
      const RimPoint rim = profile.PointAtAngle(a);
      const double expected =
          0.2 - std::hypot(rim.position[0], rim.position[1]);
      const double world = a + lid_angle;
      const mjtNum start[3] = {center[0] + 0.2 * std::cos(world),
                               center[1] + 0.2 * std::sin(world), center[2]};
      const mjtNum direction[3] = {-std::cos(world), -std::sin(world), 0};
      const double hit =
          RayToGeom(m, d.get(), scene.index().lid_geom, start, direction);
      ASSERT_GT(hit, 0) << spec.name << " ray " << i << " missed";
      EXPECT_NEAR(hit, expected, 2e-4) << spec.name << " ray " << i;
    }
    // Every guide sits on the rim.
    for (int g : scene.index().guide_site) {
      const double* local = m->site_pos + 3 * g;
      EXPECT_NEAR(profile.SignedDistance(local[0], local[1]), 0, 1e-9);
    }
  }
}

}  // namespace

// gtest prints a parameter by its name, not its bytes (found by ADL, so in
// the type's namespace).
void PrintTo(const LidShapeSpec& entry, std::ostream* out) {
  *out << entry.name;
}

namespace {

INSTANTIATE_TEST_SUITE_P(
    Registry, LidShapeRegistryTest, ::testing::ValuesIn(LidShapeRegistry()),
    [](const ::testing::TestParamInfo<LidShapeSpec>& info) {
      return info.param.name;
    });

TEST(LidShapeRegistry, NamesAreUniqueAndUnknownOnesAreListed) {
  std::set<std::string> names;
  std::set<int> shapes;
  for (const LidShapeSpec& spec : LidShapeRegistry()) {
    EXPECT_TRUE(names.insert(spec.name).second) << spec.name;
    EXPECT_TRUE(shapes.insert(static_cast<int>(spec.shape)).second);
  }
  try {
    ParseLidShape("cone");
    FAIL() << "cone parsed";
  } catch (const std::invalid_argument& e) {
    // "unknown lid shape 'cone': expected cylinder, square or hexagon"
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("unknown lid shape 'cone': expected cylinder, ", 0),
              0u)
        << what;
    for (const std::string& name : LidShapeNames())
      EXPECT_NE(what.find(name), std::string::npos) << what;
  }
  EXPECT_EQ(LidShapeChoices().rfind("cylinder | square | hexagon", 0), 0u);
}

TEST(LidShapeRegistry, ListsAreCheckedWhole) {
  const auto both = ParseLidShapeList("hexagon,cylinder", "--lid");
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0], LidShape::kHexagon);
  EXPECT_THROW(ParseLidShapeList("cylinder,cylinder", "--lid"),
               std::invalid_argument);
  EXPECT_THROW(ParseLidShapeList("cylinder,,square", "--lid"),
               std::invalid_argument);
  EXPECT_THROW(ParseLidShapeList("", "--lid"), std::invalid_argument);
  EXPECT_THROW(ParseLidShapeList("cylinder,cone", "--lid"),
               std::invalid_argument);
}

}  // namespace
}  // namespace t2m::sim
