// The generated scene: it loads cleanly, rests stably, has the spec's joints,
// the lid hinge behaves as its parameters imply, guides and taxels ride on
// their bodies.
#include "sim/scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "sim/kinematics/grasp_pose.h"
#include "sim/scene/scene_builder.h"

namespace t2m::sim {
namespace {

struct SpecRow {
  const char* name;
  double lower, upper;
};
// Restated from ../shared/specs/shadow-hand.md, independently of the source.
constexpr SpecRow kSpec[] = {
    {"rh_FFJ4", -0.349, 0.349}, {"rh_FFJ3", -0.262, 1.571},
    {"rh_FFJ2", 0, 1.571},      {"rh_FFJ1", 0, 1.571},
    {"rh_MFJ4", -0.349, 0.349}, {"rh_MFJ3", -0.262, 1.571},
    {"rh_MFJ2", 0, 1.571},      {"rh_MFJ1", 0, 1.571},
    {"rh_RFJ4", -0.349, 0.349}, {"rh_RFJ3", -0.262, 1.571},
    {"rh_RFJ2", 0, 1.571},      {"rh_RFJ1", 0, 1.571},
    {"rh_LFJ5", 0, 0.785},      {"rh_LFJ4", -0.349, 0.349},
    {"rh_LFJ3", -0.262, 1.571}, {"rh_LFJ2", 0, 1.571},
    {"rh_LFJ1", 0, 1.571},      {"rh_THJ5", -1.047, 1.047},
    {"rh_THJ4", 0, 1.222},      {"rh_THJ3", -0.209, 0.209},
    {"rh_THJ2", -0.698, 0.698}, {"rh_THJ1", -0.262, 1.571},
};

SceneParams Params(LidShape shape, double radius) {
  SceneParams p;
  p.lid.shape = shape;
  p.lid.radius = radius;
  return p;
}

TEST(Scene, JointsMatchTheSpec) {
  const Scene scene(SceneParams{});
  const mjModel* m = scene.model();
  EXPECT_EQ(m->nu, 22);
  EXPECT_EQ(m->njnt, 23);  // 22 finger joints + the lid hinge; wrist fixed
  int found = 0;
  for (const SpecRow& row : kSpec) {
    const int j = mj_name2id(m, mjOBJ_JOINT, row.name);
    ASSERT_GE(j, 0) << row.name;
    EXPECT_NEAR(m->jnt_range[2 * j], row.lower, 1e-9) << row.name;
    EXPECT_NEAR(m->jnt_range[2 * j + 1], row.upper, 1e-9) << row.name;
    EXPECT_TRUE(m->jnt_limited[j]) << row.name;
    ++found;
  }
  EXPECT_EQ(found, 22);
  EXPECT_LT(mj_name2id(m, mjOBJ_JOINT, "rh_WRJ1"), 0);
  // Primitive collision geoms only on the hand.
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != scene.index().lid_body) {
      EXPECT_NE(m->geom_type[g], mjGEOM_MESH);
    }
  }
}

// Each lid shape and three sizes: loads without warnings and rests stably
// for 10 s in the pre-grasp pose with the targets held.
class SceneAtRest
    : public ::testing::TestWithParam<std::tuple<LidShape, double>> {};

TEST_P(SceneAtRest, TenSecondsStable) {
  const auto [shape, radius] = GetParam();
  const long warnings_before = MujocoWarningCount();
  const Scene scene(Params(shape, radius));  // throws on compile warnings
  const mjModel* m = scene.model();
  DataPtr d = MakeData(m);
  GraspParams hover;
  hover.standoff = 0.006;  // pre-grasp: pads hover clear of the rim
  hover.clear_corners = true;
  hover.height_fraction = 1.0;  // level with the top edge, above the side
  const auto pose = SolveGraspPose(scene, d.get(), hover);
  scene.Reset(m, d.get());
  for (int i = 0; i < kNumHandJoints; ++i) {
    d->qpos[scene.index().joint_qpos[i]] = pose[i];
    d->ctrl[scene.index().actuator[i]] = pose[i];
  }
  mj_forward(m, d.get());
  const double lid0 = scene.LidAngle(d.get());
  double deepest = 0;
  const int steps = static_cast<int>(10.0 / m->opt.timestep);
  for (int t = 0; t < steps; ++t) {
    mj_step(m, d.get());
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (con.geom1 == scene.index().lid_geom ||
          con.geom2 == scene.index().lid_geom)
        deepest = std::min(deepest, static_cast<double>(con.dist));
    }
  }
  for (int i = 0; i < m->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i]));
  EXPECT_LT(std::abs(scene.LidAngle(d.get()) - lid0), 0.01);
  EXPECT_GT(deepest, -0.002) << "fingertip-lid penetration";
  EXPECT_EQ(MujocoWarningCount(), warnings_before);
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << w;
  // Gravity compensation: the hand holds its pose (target tracking error).
  for (int i = 0; i < kNumHandJoints; ++i)
    EXPECT_NEAR(d->qpos[scene.index().joint_qpos[i]], pose[i], 0.05)
        << kHandJoints[i].name;
}

INSTANTIATE_TEST_SUITE_P(ShapesAndSizes, SceneAtRest,
                         ::testing::Combine(::testing::ValuesIn(AllLidShapes()),
                                            ::testing::Values(0.030, 0.040,
                                                              0.045)));

TEST(Scene, ExportedXmlLoadsAsWritten) {
  const Scene scene(Params(LidShape::kHexagon, 0.035));
  const std::string path = ::testing::TempDir() + "/t2m_scene.xml";
  std::ofstream(path) << scene.xml();
  ModelPtr reloaded = LoadModelFromFile(path);
  EXPECT_EQ(reloaded->nq, scene.model()->nq);
  EXPECT_EQ(reloaded->ngeom, scene.model()->ngeom);
  EXPECT_EQ(reloaded->nmesh, 1);  // the hexagonal prism
  std::remove(path.c_str());
}

TEST(Scene, HexagonIsAPrismNotACylinder) {
  const Scene scene(Params(LidShape::kHexagon, 0.040));
  const mjModel* m = scene.model();
  ASSERT_EQ(m->geom_type[scene.index().lid_geom], mjGEOM_MESH);
  EXPECT_EQ(m->mesh_vertnum[0], 12);
}

// The hinge: a spring settles at θ = τ/k; dry friction f holds the lid
// below f and lets it slide at ω = (τ − f)/c above it.
TEST(Scene, LidHingeSpringSettlesAtTorqueOverStiffness) {
  SceneParams p;
  p.lid.stiffness = 0.05;  // stiffer than default so the test settles fast
  p.lid.friction_loss = 0;
  const Scene scene(p);
  const mjModel* m = scene.model();
  DataPtr d = MakeData(m);
  for (double torque : {0.02, 0.04, -0.03}) {
    scene.Reset(m, d.get());
    d->qfrc_applied[scene.index().lid_dof] = torque;
    for (int t = 0; t < 4000; ++t) mj_step(m, d.get());
    EXPECT_NEAR(scene.LidAngle(d.get()), torque / p.lid.stiffness,
                0.02 * std::abs(torque / p.lid.stiffness));
    EXPECT_NEAR(scene.LidVelocity(d.get()), 0, 1e-3);
  }
}

TEST(Scene, LidHingeDryFrictionAndDamping) {
  SceneParams p;
  p.lid.stiffness = 0;
  const Scene scene(p);
  const mjModel* m = scene.model();
  DataPtr d = MakeData(m);
  const double f = p.lid.friction_loss, c = p.lid.damping;
  for (double torque : {2 * f, -3 * f}) {
    scene.Reset(m, d.get());
    d->qfrc_applied[scene.index().lid_dof] = torque;
    for (int t = 0; t < 600; ++t) mj_step(m, d.get());
    const double expected = (torque - std::copysign(f, torque)) / c;
    EXPECT_NEAR(scene.LidVelocity(d.get()), expected,
                0.05 * std::abs(expected));
  }
  scene.Reset(m, d.get());
  d->qfrc_applied[scene.index().lid_dof] = 0.5 * f;
  for (int t = 0; t < 240; ++t) mj_step(m, d.get());
  EXPECT_LT(std::abs(scene.LidAngle(d.get())), 0.01) << "held by friction";
}

TEST(Scene, GuidesMoveWithTheLid) {
  const Scene scene(Params(LidShape::kSquare, 0.040));
  const mjModel* m = scene.model();
  DataPtr d = MakeData(m);
  scene.Reset(m, d.get());
  ASSERT_EQ(scene.index().guide_site.size(), 16u);
  std::vector<double> before;
  for (int s : scene.index().guide_site)
    before.insert(before.end(), d->site_xpos + 3 * s, d->site_xpos + 3 * s + 3);
  const double angle = 0.7;
  d->qpos[scene.index().lid_qpos] = angle;
  mj_forward(m, d.get());
  for (size_t i = 0; i < scene.index().guide_site.size(); ++i) {
    const double* x = d->site_xpos + 3 * scene.index().guide_site[i];
    const double bx = before[3 * i], by = before[3 * i + 1];
    EXPECT_NEAR(x[0], std::cos(angle) * bx - std::sin(angle) * by, 1e-9);
    EXPECT_NEAR(x[1], std::sin(angle) * bx + std::cos(angle) * by, 1e-9);
    EXPECT_NEAR(x[2], before[3 * i + 2], 1e-9);
    // On the rim at mid-height of the side.
    EXPECT_NEAR(x[2],
                scene.params().bottle_height + 0.5 * scene.params().lid.height,
                1e-9);
  }
}

TEST(Scene, TaxelsMoveWithTheirFingertip) {
  const Scene scene(SceneParams{});
  const mjModel* m = scene.model();
  DataPtr d = MakeData(m);
  scene.Reset(m, d.get());
  const int k = scene.taxels_per_finger();
  ASSERT_EQ(static_cast<int>(scene.index().taxel_site.size()), 5 * k);
  auto distance_to_pad = [&](int f, int j) {
    const double* t = d->site_xpos + 3 * scene.index().taxel_site[f * k + j];
    const double* p = d->site_xpos + 3 * scene.index().pad_site[f];
    return std::hypot(t[0] - p[0], t[1] - p[1], t[2] - p[2]);
  };
  const int ff = 0;
  const double taxel_before = d->site_xpos[3 * scene.index().taxel_site[0] + 2];
  const double rigid = distance_to_pad(ff, 0);
  const double other_before = d->site_xpos[3 * scene.index().taxel_site[k] + 2];
  d->qpos[scene.index().joint_qpos[1]] = 1.0;  // FFJ3 flexes the first finger
  mj_forward(m, d.get());
  EXPECT_LT(d->site_xpos[3 * scene.index().taxel_site[0] + 2],
            taxel_before - 0.02);
  EXPECT_NEAR(distance_to_pad(ff, 0), rigid, 1e-9);
  EXPECT_NEAR(d->site_xpos[3 * scene.index().taxel_site[k] + 2], other_before,
              1e-12);
}

}  // namespace
}  // namespace t2m::sim
