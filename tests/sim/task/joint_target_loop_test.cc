// The joint loop between policy steps, and the env at the paper's 10 Hz:
// six 60 Hz ticks per policy step, each moving the command toward the held
// target by control.joint_ema, exactly as a JointTargetLoop (hwsim's loop)
// does for the same target sequence.
#include "sim/task/joint_target_loop.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/task/env_assembly.h"
#include "sim/task/env_config.h"
#include "tests/sim/task/quiet_params.h"

namespace t2m::sim {
namespace {

TEST(JointTargetLoop, ConvergesGeometricallyAndPassesThroughAtOne) {
  JointTargetLoop half(0.5);
  JointValues start{}, target{};
  target.fill(1.0);
  half.Reset(start);
  for (int t = 0; t < 6; ++t) half.Tick(target);
  EXPECT_NEAR(half.command()[3], 1.0 - std::pow(0.5, 6), 1e-15);
  JointTargetLoop none(1.0);
  none.Reset(start);
  EXPECT_EQ(none.Tick(target), target);
  EXPECT_THROW(JointTargetLoop(0.0), std::invalid_argument);
  EXPECT_THROW(JointTargetLoop(1.5), std::invalid_argument);
}

// The real hand's URDF speeds: 2 rad/s on a finger joint, 4 on THJ5; a far
// target is reached at that speed, then held, and the ticks are counted.
TEST(JointTargetLoop, TheSpeedLimitsBoundEachTickAndStillReachTheTarget) {
  const double tick = 1.0 / 60;
  JointTargetLoop loop(1.0, true, tick);
  JointValues start{}, target{};
  loop.Reset(start);
  int ffj3 = -1, thj5 = -1;
  for (int j = 0; j < kNumHandJoints; ++j) {
    if (std::string(kHandJoints[j].name) == "rh_FFJ3") ffj3 = j;
    if (std::string(kHandJoints[j].name) == "rh_THJ5") thj5 = j;
  }
  ASSERT_GE(ffj3, 0);
  ASSERT_GE(thj5, 0);
  target[ffj3] = 1.0;   // 30 ticks at 2 rad/s
  target[thj5] = -1.0;  // 15 ticks at 4 rad/s
  loop.Tick(target);
  EXPECT_NEAR(loop.command()[ffj3], 2.0 * tick, 1e-12);
  EXPECT_NEAR(loop.command()[thj5], -4.0 * tick, 1e-12);
  for (int t = 1; t < 40; ++t) loop.Tick(target);
  EXPECT_NEAR(loop.command()[ffj3], 1.0, 1e-12);
  EXPECT_NEAR(loop.command()[thj5], -1.0, 1e-12);
  EXPECT_EQ(loop.limited_ticks(), 30);  // until the slower joint arrived
  // A target within one tick's reach passes unchanged.
  target[ffj3] = 1.0 + 0.5 * 2.0 * tick;
  loop.Tick(target);
  EXPECT_DOUBLE_EQ(loop.command()[ffj3], target[ffj3]);
  EXPECT_THROW(JointTargetLoop(1.0, true, 0.0), std::invalid_argument);
}

TEST(JointTargetLoop, TheEnvsPlantAppliesTheSpeedLimitWhenAsked) {
  const EnvParams limited =
      ParseEnvConfig("task: {version: 3}", {"control.joint_speed_limit=true"});
  EXPECT_TRUE(limited.control.joint_speed_limit);
  EXPECT_FALSE(ParseEnvConfig("task: {version: 3}").control.joint_speed_limit);
  const EnvAssembly assembly(limited);
  const std::unique_ptr<LidEnv> env = assembly.MakeEnv();
  env->Reset(1);
  EXPECT_TRUE(env->plant().joint_loop().speed_limited());
  double full[kNumHandJoints];
  for (double& a : full) a = 1;
  // Action 1 at 60 Hz asks 6 rad/s of every joint: the limit holds it.
  for (int t = 0; t < 5; ++t) env->Step(full);
  EXPECT_GT(env->plant().joint_loop().limited_ticks(), 0);
}

TEST(PolicyRate, TenHertzIsSixTicksOfTheHeldTargetThroughTheLoop) {
  EnvParams p = QuietParams();
  p.control.policy_rate = 10;
  p.control.joint_ema = 0.5;
  EXPECT_EQ(p.TicksPerPolicyStep(), 6);
  EXPECT_NEAR(p.PolicyDt(), 0.1, 1e-12);
  const EnvAssembly env(p);
  auto e = env.MakeEnv();
  e->Reset(9);
  JointTargetLoop hwsim_loop(0.5);  // what hwsim runs at hand.ema 0.5
  hwsim_loop.Reset(e->targets());
  const double t0 = e->data()->time;
  JointValues a{};
  for (int step = 0; step < 3; ++step) {
    a.fill(step % 2 == 0 ? 0.8 : -0.4);
    e->Step(a.data());
    for (int tick = 0; tick < 6; ++tick) hwsim_loop.Tick(e->targets());
    for (int j = 0; j < kNumHandJoints; ++j)
      EXPECT_DOUBLE_EQ(e->data()->ctrl[env.scene().index().actuator[j]],
                       hwsim_loop.command()[j])
          << "step " << step << " joint " << j;
  }
  EXPECT_NEAR(e->data()->time - t0, 0.3, 1e-9);
}

TEST(PolicyRate, ARateThatIsNotADivisorOfTheTickRateIsRefused) {
  try {
    ParseEnvConfig("", {"control.policy_rate=7"}, "test.yaml");
    FAIL() << "7 Hz accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control.policy_rate"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NEAR(ParseEnvConfig("", {"control.policy_rate=20"}).PolicyDt(), 0.05,
              1e-12);
  EXPECT_NEAR(ParseEnvConfig("", {}).PolicyDt(), 1.0 / 60, 1e-12);
}

}  // namespace
}  // namespace t2m::sim
