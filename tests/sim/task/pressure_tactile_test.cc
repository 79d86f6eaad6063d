// Pressure tactile (tactile.observation: pressure): one reading per
// fingertip from the pad's contact normal force, as the real hand's PST
// sensors give; the actor's view rule that env and deploy share.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/control/scripted_twist.h"
#include "sim/sensing/fingertip_pressure.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/actor_tactile.h"
#include "sim/task/env_assembly.h"
#include "sim/task/env_config.h"
#include "tests/sim/task/quiet_params.h"

namespace t2m::sim {
namespace {

EnvParams PressureParams(double noise) {
  EnvParams p = QuietParams();
  p.randomization.lid_friction = false;
  p.init.lid_angle_range = 0;
  p.tactile.observation = TactileObservation::kPressure;
  p.tactile.encoder = "pressure";
  p.tactile.pressure.noise_std = noise;
  return p;
}

TEST(PressureReading, GainNoiseAndSaturation) {
  PressureSensorParams sensor;  // 10 N full scale, gain 1
  EXPECT_DOUBLE_EQ(PressureReading(2.0, 0.0, sensor), 0.2);
  EXPECT_DOUBLE_EQ(PressureReading(2.0, 0.5, sensor), 0.25);  // noise in N
  EXPECT_DOUBLE_EQ(PressureReading(0.0, -0.3, sensor), 0.0);  // never < 0
  EXPECT_DOUBLE_EQ(PressureReading(25.0, 0.0, sensor), 1.0);  // saturates
  sensor.gain = 1.5;  // a sensor reading 50% high
  EXPECT_DOUBLE_EQ(PressureReading(2.0, 0.0, sensor), 0.3);
}

// Twisting the lid with the scripted gait: the pads read their normal force
// through the sensor (noise off here) and the observation carries exactly
// that. (A pressed pad need not be near a guide: the taxels see the guides,
// the pressure sensor any contact.)
TEST(PressureTactile, TheActorReadsEachPadsNormalForce) {
  const EnvAssembly assembly(PressureParams(0.0));
  auto env = assembly.MakeEnv();
  env->Reset(4);
  EXPECT_EQ(env->layout().tactile.size, kNumFingers);
  ScriptedTwistController controller(assembly.scene(), env->pregrasp(), {});
  std::vector<double> obs(env->layout().obs_dim);
  double action[kNumHandJoints];
  int pressed = 0;
  double max_force = 0;
  for (int t = 0; t < 60; ++t) {
    env->ObservationDouble(obs.data());
    controller.Act(env->layout(), obs.data(), action);
    env->Step(action);
    env->ObservationDouble(obs.data());
    for (int f = 0; f < kNumFingers; ++f) {
      const double force = env->pad_force()[f];
      const double z = obs[env->layout().tactile.offset + f];
      EXPECT_NEAR(z, std::min(force / 10.0, 1.0), 1e-12);
      EXPECT_GE(z, 0.0);
      EXPECT_LE(z, 1.0);
      pressed += force > 0.05 ? 1 : 0;
      max_force = std::max(max_force, force);
    }
  }
  EXPECT_GT(pressed, 60) << "the pads press the lid while they twist it";
  // Forces of a grasp, not of a solver blow-up: the actuators' torques
  // over the fingers' lever arms allow a few newtons per pad.
  EXPECT_LT(max_force, 20.0);
  EXPECT_GT(max_force, 0.2);
}

TEST(PressureTactile, NoiseIsSeededAndAbsentInTheAir) {
  EnvParams p = PressureParams(0.2);
  p.init.pregrasp_standoff = 0.025;  // pads clear of the lid: no force
  p.termination_distance = 1.0;
  const EnvAssembly assembly(p);
  auto a = assembly.MakeEnv(), b = assembly.MakeEnv();
  a->Reset(9);
  b->Reset(9);
  std::vector<double> oa(a->layout().obs_dim), ob(b->layout().obs_dim);
  const double zero[kNumHandJoints] = {};
  double readings = 0;
  for (int t = 0; t < 20; ++t) {
    a->Step(zero);
    b->Step(zero);
    a->ObservationDouble(oa.data());
    b->ObservationDouble(ob.data());
    EXPECT_EQ(oa, ob) << "same seed, same readings";
    for (int f = 0; f < kNumFingers; ++f) {
      EXPECT_EQ(a->pad_force()[f], 0.0);
      readings += oa[a->layout().tactile.offset + f];
    }
  }
  // Only noise: positive half-normal at 0.2 N / 10 N: mean 0.008 per read.
  EXPECT_GT(readings, 0.0);
  EXPECT_LT(readings / (20 * kNumFingers), 0.02);
}

TEST(PressureTactile, ObservationAndEncoderComeTogether) {
  EnvParams p = QuietParams();
  p.tactile.observation = TactileObservation::kPressure;
  try {
    p.Validate();
    FAIL() << "pressure with the pooled encoder was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("needs tactile.encoder: pressure"),
              std::string::npos)
        << e.what();
  }
  p = QuietParams();
  p.tactile.encoder = "pressure";
  try {
    p.Validate();
    FAIL() << "the pressure encoder on taxel distances was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("needs tactile.observation: pressure"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(PressureParams(0.05).Validate());
  const EnvParams parsed = ParseEnvConfig(
      "tactile:\n  observation: pressure\n  encoder: pressure\n"
      "  pressure_full_scale: 5\n  pressure_gain: 0.8\n",
      {}, "test");
  EXPECT_EQ(parsed.tactile.observation, TactileObservation::kPressure);
  EXPECT_DOUBLE_EQ(parsed.tactile.pressure.full_scale, 5.0);
  EXPECT_DOUBLE_EQ(parsed.tactile.pressure.gain, 0.8);
  EXPECT_THROW(ParseEnvConfig("tactile:\n  pressure_full_scale: 0\n", {}, "t"),
               std::invalid_argument);
}

TEST(ActorTactileView, ContactClampsDistancesOthersPassThem) {
  TactileReadings r;
  r.Resize(2);
  std::fill(r.distance.begin(), r.distance.end(), 0.02);
  r.distance[0] = 0.001;
  TactileParams t;  // distance
  TactileReadings same = r;
  ApplyActorTactileView(t, same);
  EXPECT_EQ(same.distance, r.distance);
  t.observation = TactileObservation::kContact;
  ApplyActorTactileView(t, same);
  EXPECT_DOUBLE_EQ(same.distance[0], 0.001);
  EXPECT_DOUBLE_EQ(same.distance[1], t.epsilon);
  EXPECT_DOUBLE_EQ(
      *std::max_element(same.distance.begin(), same.distance.end()), t.epsilon);
}

}  // namespace
}  // namespace t2m::sim
