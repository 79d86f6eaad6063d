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
