// The physics and sensing beyond the v1 task: the lid's brake and speed
// limit (the baseline code's cap), actuator gain scales, per-episode
// dynamics randomization, contact-only tactile, action latency and drops,
// frame latency. Each is off by default, and off draws nothing.
#include "sim/task/episode_dynamics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "sim/task/env_assembly.h"
#include "sim/task/env_config.h"
#include "tests/sim/task/quiet_params.h"

namespace t2m::sim {
namespace {

// Lid speed (rad/s, max |ω| seen) under a constant opening torque on the
// lid, hand holding its pre-grasp away from it.
double MaxLidSpeedUnderTorque(EnvParams p, double torque, double* turned) {
  p.virtual_torque.mode = VirtualTorqueMode::kOff;
  p.init.pregrasp_standoff = 0.025;  // pads clear of the lid
  p.termination_distance = 1.0;
  const EnvAssembly env(p);
  auto lid_env = env.MakeEnv();
  lid_env->Reset(1);
  const double zero[kNumHandJoints] = {};
  double fastest = 0;
  const double start = env.scene().LidAngle(lid_env->data());
  for (int t = 0; t < 60; ++t) {
    lid_env->mutable_data()
        ->xfrc_applied[6 * env.scene().index().lid_body + 5] = torque;
    lid_env->Step(zero);
    fastest =
        std::max(fastest, std::abs(env.scene().LidVelocity(lid_env->data())));
  }
  *turned = env.scene().LidAngle(lid_env->data()) - start;
  return fastest;
}

TEST(LidResistance, TheSpeedLimitHoldsUnderATorqueThatWouldExceedIt) {
  EnvParams p = QuietParams();
  double turned = 0;
  EXPECT_GT(MaxLidSpeedUnderTorque(p, 0.2, &turned), 6.0) << "no limit";
  p.scene.lid.max_speed = 3.0;
  EXPECT_LE(MaxLidSpeedUnderTorque(p, 0.2, &turned), 3.0 + 1e-9);
  EXPECT_GT(turned, 2.0) << "it still turns, at the limit (1 s at 3 rad/s)";
  EXPECT_LE(turned, 3.0 + 1e-6);
}

TEST(LidResistance, TheBrakeHoldsATorqueBelowIt) {
  EnvParams p = QuietParams();
  p.randomization.lid_friction = false;
  double turned = 0;
  MaxLidSpeedUnderTorque(p, 0.1, &turned);
  EXPECT_GT(turned, 1.0) << "0.1 N·m turns an unbraked lid";
  p.scene.lid.brake_torque = 0.3;  // the baseline code's value
  MaxLidSpeedUnderTorque(p, 0.1, &turned);
  // Held by 0.32 N·m of dry friction, up to the creep of MuJoCo's soft
  // friction constraint.
  EXPECT_LT(std::abs(turned), 0.05);
}

TEST(HandGains, ScalesReachTheCompiledActuators) {
  EnvParams p;
  const EnvAssembly nominal(p);
  p.scene.hand.kp_scale = 1.5;
  p.scene.hand.force_limit_scale = 0.5;
  const EnvAssembly stiff(p);
  const mjModel* a = nominal.scene().model();
  const mjModel* b = stiff.scene().model();
  for (int i = 0; i < a->nu; ++i) {
    EXPECT_NEAR(b->actuator_gainprm[i * mjNGAIN],
                1.5 * a->actuator_gainprm[i * mjNGAIN], 1e-9);
    EXPECT_NEAR(b->actuator_forcerange[2 * i + 1],
                0.5 * a->actuator_forcerange[2 * i + 1], 1e-9);
  }
}

TEST(EpisodeDynamics, DrawsWithinRangesWritesAbsoluteValuesAndIsSeeded) {
  EnvParams p = ParseEnvConfig(
      "", {"randomization.actuator_kp=[0.8, 1.1]",
           "randomization.lid_mass=[2, 2]", "randomization.lid_position=0.01"});
  const EnvAssembly env(p);
  EpisodeDynamics a(env.scene(), p.randomization);
  EpisodeDynamics b(env.scene(), p.randomization);
  ASSERT_TRUE(a.active());
  std::mt19937_64 r1(7), r2(7);
  a.Draw(r1);
  b.Draw(r2);
  EXPECT_EQ(a.scales().actuator_kp, b.scales().actuator_kp);
  EXPECT_GE(a.scales().actuator_kp, 0.8);
  EXPECT_LE(a.scales().actuator_kp, 1.1);
  EXPECT_EQ(a.scales().lid_mass, 2.0);
  EXPECT_LE(std::abs(a.scales().lid_offset[0]), 0.01);
  // Applied twice into a shared workspace: absolute, not compounded.
  ModelPtr workspace = CopyModel(env.scene().model());
  a.Apply(workspace.get());
  a.Apply(workspace.get());
  const int body = env.scene().index().lid_body;
  EXPECT_NEAR(workspace->body_mass[body],
              2.0 * env.scene().model()->body_mass[body], 1e-12);
  EXPECT_NEAR(
      workspace->body_pos[3 * body],
      env.scene().model()->body_pos[3 * body] + a.scales().lid_offset[0],
      1e-12);
  // Off by default, and off draws nothing from the episode's stream.
  EpisodeDynamics off(env.scene(), RandomizationParams{});
  EXPECT_FALSE(off.active());
  std::mt19937_64 r3(7), r4(7);
  off.Draw(r3);
  EXPECT_EQ(r3(), r4());
}

TEST(ContactOnlyTactile, TheActorSeesNothingBeyondEpsilon) {
  EnvParams p = QuietParams();  // pads hover 6 mm out: beyond ε = 5 mm
  const EnvAssembly distance(p);
  p.tactile.observation = TactileObservation::kContact;
  const EnvAssembly contact(p);
  auto a = distance.MakeEnv(), b = contact.MakeEnv();
  a->Reset(3);
  b->Reset(3);
  std::vector<double> oa(a->layout().obs_dim), ob(b->layout().obs_dim);
  a->ObservationDouble(oa.data());
  b->ObservationDouble(ob.data());
  const auto& t = a->layout().tactile;
  int clamped = 0;
  for (int f = 0; f < kNumFingers; ++f) {
    // Pooled features per finger: G_i, max cd, min d in cm.
    const int min_d = t.offset + 3 * f + 2;
    EXPECT_DOUBLE_EQ(ob[min_d], std::min(oa[min_d], 100 * p.tactile.epsilon));
    clamped += oa[min_d] > 100 * p.tactile.epsilon ? 1 : 0;
  }
  EXPECT_GT(clamped, 0) << "some pad starts beyond ε";
  // The critic's privileged distances are the true ones.
  EXPECT_EQ(a->tactile().distance, b->tactile().distance);
}

TEST(Latency, ADelayedActionIsThePreviousOneAndADroppedOneHoldsTheTargets) {
  EnvParams p = QuietParams();
  p.randomization.action_latency = 0.999999;  // every step but the first
  const EnvAssembly late_env(p);
  const EnvAssembly now_env(QuietParams());
  auto late = late_env.MakeEnv(), now = now_env.MakeEnv();
  late->Reset(2);
  now->Reset(2);
  JointValues a1, a2, a3;
  a1.fill(0.5);
  a2.fill(-0.3);
  a3.fill(0.9);
  late->Step(a1.data());
  late->Step(a2.data());
  late->Step(a3.data());
  now->Step(a1.data());
  now->Step(a1.data());
  now->Step(a2.data());
  for (int i = 0; i < kNumHandJoints; ++i)
    EXPECT_DOUBLE_EQ(late->targets()[i], now->targets()[i]) << i;

  EnvParams d = QuietParams();
  d.randomization.action_drop = 0.999999;
  const EnvAssembly drop_env(d);
  auto dropping = drop_env.MakeEnv();
  dropping->Reset(2);
  const JointValues start = dropping->targets();
  for (int t = 0; t < 5; ++t) dropping->Step(a3.data());
  EXPECT_EQ(dropping->targets(), start);
}

TEST(Latency, AStaleFrameRepeatsThePreviousObservation) {
  EnvParams p = QuietParams();
  p.randomization.frame_latency = 0.999999;
  const EnvAssembly env(p);
  auto e = env.MakeEnv();
  e->Reset(4);
  std::vector<double> first(e->layout().obs_dim), later(first.size());
  e->ObservationDouble(first.data());
  JointValues a;
  a.fill(0.7);
  for (int t = 0; t < 3; ++t) e->Step(a.data());
  e->ObservationDouble(later.data());
  EXPECT_EQ(first, later);
  // Noise instead: every value moves, by about its std.
  EnvParams n = QuietParams();
  n.randomization.observation_noise_std = 0.01;
  const EnvAssembly noisy(n), clean(QuietParams());
  auto x = noisy.MakeEnv(), y = clean.MakeEnv();
  x->Reset(4);
  y->Reset(4);
  std::vector<double> ox(first.size()), oy(first.size());
  x->ObservationDouble(ox.data());
  y->ObservationDouble(oy.data());
  double sq = 0;
  for (size_t i = 0; i < ox.size(); ++i)
    sq += (ox[i] - oy[i]) * (ox[i] - oy[i]);
  EXPECT_NEAR(std::sqrt(sq / ox.size()), 0.01, 0.004);
}

}  // namespace
}  // namespace t2m::sim
