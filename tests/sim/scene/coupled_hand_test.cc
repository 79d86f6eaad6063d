// The coupled hand (hand.actuation coupled): the real Shadow Hand's one motor
// per finger for J1 and J2 (J0 = J1 + J2), and the contact softness keys.
// The independent scene must stay exactly what every policy trained on.
#include <gtest/gtest.h>

#include <string>

#include "sim/scene/scene.h"
#include "sim/scene/scene_builder.h"
#include "sim/scene/scene_params.h"
#include "sim/scene/shadow_hand_spec.h"

namespace t2m::sim {
namespace {

SceneParams Coupled() {
  SceneParams p;
  p.hand.actuation = HandActuation::kCoupled;
  return p;
}

int JointIndex(const std::string& name) {
  for (int i = 0; i < kNumHandJoints; ++i)
    if (name == kHandJoints[i].name) return i;
  return -1;
}

TEST(CoupledHand, EighteenActuatorsWithFourJ0Tendons) {
  const Scene scene(Coupled());
  const mjModel* m = scene.model();
  EXPECT_EQ(m->nu, 18);  // 22 - 8 J1/J2 + 4 J0
  EXPECT_EQ(m->ntendon, 8);
  for (const char* code : kCoupledFingerCodes) {
    const std::string prefix = std::string("rh_") + code;
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, ("A_" + prefix + "J0").c_str());
    ASSERT_GE(a, 0) << code;
    EXPECT_EQ(m->actuator_trntype[a], mjTRN_TENDON);
    EXPECT_NEAR(m->actuator_gainprm[a * mjNGAIN], kCoupledJ0Kp, 1e-12);
    EXPECT_LT(mj_name2id(m, mjOBJ_ACTUATOR, ("A_" + prefix + "J1").c_str()), 0);
  }
  EXPECT_EQ(scene.index().coupled.size(), 4u);
  EXPECT_EQ(scene.index().actuator[JointIndex("rh_FFJ1")], -1);
  EXPECT_GE(scene.index().actuator[JointIndex("rh_FFJ3")], 0);
}

TEST(CoupledHand, WriteTargetsCommandsJ0AsTheSumOfJ1AndJ2) {
  const Scene scene(Coupled());
  DataPtr data = MakeData(scene.model());
  JointValues targets{};
  for (int i = 0; i < kNumHandJoints; ++i) targets[i] = 0.01 * (i + 1);
  scene.WriteTargets(targets, data.get());
  for (const SceneIndex::CoupledFinger& f : scene.index().coupled)
    EXPECT_NEAR(data->ctrl[f.actuator], targets[f.j1] + targets[f.j2], 1e-12);
  const int j3 = JointIndex("rh_MFJ3");
  EXPECT_EQ(data->ctrl[scene.index().actuator[j3]], targets[j3]);
}

TEST(CoupledHand, TendonTracksJ0AndKeepsJ1BelowJ2) {
  // Command J0 = 1.6 rad with J1 asked higher than J2: the one motor only
  // sees the sum, and the limited tendon keeps J1 <= J2.
  const Scene scene(Coupled());
  const mjModel* m = scene.model();
  DataPtr data = MakeData(m);
  scene.Reset(m, data.get());
  JointValues targets{};
  const int j1 = JointIndex("rh_FFJ1"), j2 = JointIndex("rh_FFJ2");
  targets[j1] = 1.2;
  targets[j2] = 0.4;
  for (int t = 0; t < 2000; ++t) {  // 2000 x 1/120 s: settled
    scene.WriteTargets(targets, data.get());
    mj_step(m, data.get());
  }
  const double q1 = data->qpos[scene.index().joint_qpos[j1]];
  const double q2 = data->qpos[scene.index().joint_qpos[j2]];
  EXPECT_NEAR(q1 + q2, 1.6, 0.15);
  EXPECT_LE(q1, q2 + 0.02);  // the tendon's limit, within its softness
  // The torque on J1 and J2 comes from the one tendon actuator.
  EXPECT_NEAR(scene.JointTorque(data.get(), j1),
              scene.JointTorque(data.get(), j2), 1e-9);
}

TEST(CoupledHand, IndependentXmlCarriesNoneOfIt) {
  const std::string xml = BuildSceneXml(SceneParams{});
  EXPECT_EQ(xml.find("<tendon"), std::string::npos);
  EXPECT_EQ(xml.find("solimp="), std::string::npos);
  SceneParams soft;
  soft.hand.contact_timeconst = 0.05;
  soft.hand.contact_dmin = 0.5;
  const std::string soft_xml = BuildSceneXml(soft);
  EXPECT_NE(soft_xml.find("solref=\"0.05 1\""), std::string::npos);
  EXPECT_NE(soft_xml.find("solimp=\"0.5 0.95 0.001\""), std::string::npos);
  EXPECT_NE(BuildSceneXml(Coupled()).find("A_rh_LFJ0"), std::string::npos);
}

TEST(CoupledHand, ActuationNamesRoundTripAndBadNamesSayWhat) {
  for (HandActuation a : {HandActuation::kIndependent, HandActuation::kCoupled})
    EXPECT_EQ(ParseHandActuation(HandActuationName(a)), a);
  try {
    ParseHandActuation("tendon");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected independent or coupled"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace t2m::sim
