// One plant: LidEnv's policy step and hwsim's hand loop step the same
// sim::HandPlant, so the same commands from the same state give
// bit-identical joint and lid trajectories (virtual torque on), on v1 and
// v2; and the plant's failure check catches what breaks.
#include "sim/task/hand_plant.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "sim/control/scripted_twist.h"
#include "sim/task/action_filter.h"
#include "sim/task/env_assembly.h"
#include "sim/task/env_config.h"

namespace t2m::sim {
namespace {

// The env's policy side is off (action noise, latency, drops): hwsim gets
// the targets a deploy's filter made, so the comparison is of the plants.
EnvParams QuietPolicySide(int version) {
  return ParseEnvConfig(
      "task: {version: " + std::to_string(version) + "}",
      {"randomization.action_noise=false", "randomization.action_latency=0",
       "randomization.action_drop=0", "tactile.encoder=pooled"});
}

void ExpectSameTrajectories(int version) {
  const EnvParams p = QuietPolicySide(version);
  ASSERT_TRUE(p.VirtualTorqueEnabled());
  const EnvAssembly assembly(p);
  const std::unique_ptr<LidEnv> env = assembly.MakeEnv();
  env->Reset(11);
  ASSERT_NE(env->virtual_torque(), nullptr);

  // hwsim's plant on this episode's physics, from the env's start state.
  const ModelPtr model = CopyModel(env->model());
  HandPlant plant(assembly.scene(), p, model.get(), p.control.joint_ema);
  mj_copyData(plant.data(), model.get(), env->data());
  plant.Reset(env->plant().command());
  ActionFilter deploy_filter(p.control);  // what deploy runs
  deploy_filter.Reset(env->targets());

  ScriptedTwistController twist(assembly.scene(), assembly.pregrasp());
  twist.Reset(ControlContextFor(p));
  std::vector<double> obs(env->layout().obs_dim);
  double action[kNumHandJoints];
  const int ticks = p.TicksPerPolicyStep();
  double largest_torque = 0;
  const int steps = version == 1 ? 120 : 30;  // 2 s and 3 s
  for (int t = 0; t < steps; ++t) {
    env->ObservationDouble(obs.data());
    twist.Act(env->layout(), obs.data(), action);
    const StepResult r = env->Step(action);
    ASSERT_FALSE(r.physics_reset) << "step " << t;
    const JointValues& target = deploy_filter.Apply(action);
    for (int k = 0; k < ticks; ++k) plant.Tick(target, false);
    largest_torque = std::max(largest_torque, std::abs(r.virtual_torque));
    // Bit for bit: every position and velocity, hand and lid.
    ASSERT_EQ(0, std::memcmp(plant.data()->qpos, env->data()->qpos,
                             sizeof(mjtNum) * model->nq))
        << "v" << version << ", step " << t;
    ASSERT_EQ(0, std::memcmp(plant.data()->qvel, env->data()->qvel,
                             sizeof(mjtNum) * model->nv))
        << "v" << version << ", step " << t;
  }
  // Something happened: the fingers pressed the lid (virtual torque) and
  // the lid moved.
  EXPECT_GT(largest_torque, 0) << "v" << version;
  EXPECT_GT(std::abs(env->metrics().lid_rotation), 1e-3) << "v" << version;
}

TEST(HandPlant, TheEnvAndHwsimStepTheSamePlantV1) { ExpectSameTrajectories(1); }
TEST(HandPlant, TheEnvAndHwsimStepTheSamePlantV2) { ExpectSameTrajectories(2); }

TEST(HandPlant, ATickIsTheEnvsJointLoopTick) {
  const EnvParams p = QuietPolicySide(3);
  const EnvAssembly assembly(p);
  HandPlant plant(assembly.scene(), p, assembly.scene().model(), 0.5);
  EXPECT_EQ(plant.substeps(), 2);
  // The compiled model keeps the timestep to MJCF's printed digits.
  EXPECT_NEAR(plant.tick_seconds(), 1.0 / 60, 1e-9);
  EXPECT_NEAR(1.0 / plant.tick_seconds(), p.JointLoopRate(), 1e-6);
  mjData* d = plant.data();
  assembly.scene().Reset(assembly.scene().model(), d);
  plant.Reset(assembly.pregrasp());
  JointValues target = assembly.pregrasp();
  target[0] += 0.2;
  plant.Tick(target, false);
  // The joint loop's EMA: half way in one tick.
  EXPECT_NEAR(plant.command()[0], assembly.pregrasp()[0] + 0.1, 1e-12);
  plant.Hold(false);  // holding keeps the command exactly
  EXPECT_NEAR(plant.command()[0], assembly.pregrasp()[0] + 0.1, 1e-12);
  EXPECT_EQ(plant.PhysicsFailure(), nullptr);
  d->qpos[0] = std::nan("");
  EXPECT_STREQ(plant.PhysicsFailure(), "NaN or unstable state");
}

}  // namespace
}  // namespace t2m::sim
