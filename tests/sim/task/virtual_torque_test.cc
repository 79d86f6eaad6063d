// The virtual torque: turns the lid further, grows with the squeeze, is
// driven by MuJoCo's normal force, and is switched per variant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/soft_finger_model.h"
#include "sim/control/scripted_twist.h"
#include "sim/kinematics/grasp_pose.h"
#include "sim/sensing/tactile_encoder.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_env.h"
#include "tests/sim/task/quiet_params.h"

namespace t2m::sim {
namespace {

struct TwistRun {
  double rotation = 0;
  double mean_virtual_torque = 0;
};

TwistRun RunScriptedTwist(bool virtual_torque, double squeeze) {
  EnvParams p = QuietParams();
  p.randomization.lid_friction = false;
  p.init.lid_angle_range = 0;
  p.virtual_torque.mode =
      virtual_torque ? VirtualTorqueMode::kOn : VirtualTorqueMode::kOff;
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
  env.Reset(4);
  ScriptedTwistParams sp;
  sp.squeeze = squeeze;
  ScriptedTwistController controller(scene, env.pregrasp(), sp);
  std::vector<double> obs(env.layout().obs_dim);
  double action[kNumHandJoints];
  TwistRun run;
  const int steps = 260;  // four gait cycles
  for (int t = 0; t < steps; ++t) {
    env.ObservationDouble(obs.data());
    controller.Act(env.layout(), obs.data(), action);
    run.mean_virtual_torque += env.Step(action).virtual_torque / steps;
  }
  run.rotation = env.metrics().lid_rotation;
  return run;
}

// The fast path against the integrator of record on a recorded grasp: the
// scripted twist's soft-finger inputs at every physics step (one substep
// per policy step), replayed into the exact model and into CVODE at a tight
// tolerance. Stated tolerance: torque within 1e-5 of the trace's peak.
TEST(VirtualTorque, TheExactPathMatchesTightCvodeOnARecordedGrasp) {
  EnvParams p = QuietParams();
  p.randomization.lid_friction = false;
  p.init.lid_angle_range = 0;
  p.control.substeps = 1;
  p.virtual_torque.mode = VirtualTorqueMode::kOn;
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
  env.Reset(4);
  ScriptedTwistController controller(scene, env.pregrasp(), {});
  std::vector<double> obs(env.layout().obs_dim);
  double action[kNumHandJoints];
  std::vector<std::vector<model::FingerContactInput>> grasp;
  std::vector<double> env_torque;
  for (int t = 0; t < 520; ++t) {
    env.ObservationDouble(obs.data());
    controller.Act(env.layout(), obs.data(), action);
    env.Step(action);
    grasp.push_back(env.virtual_torque()->inputs());
    env_torque.push_back(env.virtual_torque()->patch_torque());
  }
  model::SoftFingerParams tight = p.virtual_torque.model;
  tight.integrator = model::SoftFingerIntegrator::kCvode;
  tight.relative_tolerance = 1e-10;
  tight.absolute_tolerance = 1e-14;
  model::SoftFingerModel exact(kNumFingers, p.virtual_torque.model),
      reference(kNumFingers, tight);
  double peak = 0, worst = 0, replay = 0;
  int loaded = 0;
  for (size_t i = 0; i < grasp.size(); ++i) {
    const double a = exact.Step(grasp[i], p.scene.timestep);
    const double b = reference.Step(grasp[i], p.scene.timestep);
    peak = std::max(peak, std::abs(b));
    worst = std::max(worst, std::abs(a - b));
    replay = std::max(replay, std::abs(a - env_torque[i]));
    loaded += std::abs(b) > 1e-4;
  }
  EXPECT_GT(loaded, 100) << "the grasp loads the pads";
  EXPECT_GT(peak, 1e-3);
  EXPECT_LT(worst, 1e-5 * peak) << "peak " << peak;
  // The replay is the env's own computation (up to the bristle states the
  // env's settling steps left before the first recorded step).
  EXPECT_LT(replay, 1e-6 * peak);
  std::printf("recorded grasp: peak %.4g N·m, exact vs CVODE 1e-10: %.3g\n",
              peak, worst);
  EXPECT_EQ(exact.failures() + reference.failures(), 0);
}

TEST(VirtualTorque, TurnsTheLidFurther) {
  for (double squeeze : {-0.002, -0.004, -0.006}) {
    const TwistRun off = RunScriptedTwist(false, squeeze);
    const TwistRun on = RunScriptedTwist(true, squeeze);
    EXPECT_EQ(off.mean_virtual_torque, 0.0);
    EXPECT_GT(on.mean_virtual_torque, 0.0) << squeeze;
    EXPECT_GT(on.rotation, off.rotation + 0.02)
        << "squeeze " << squeeze << ": on " << on.rotation << " off "
        << off.rotation;
  }
}

struct HoldRun {
  double normal_force = 0;  // N, all fingers, at the end of the hold
  double patch_torque = 0;  // N·m, mean while the lid is pushed
};

// Closes on the rim with `squeeze` and holds (no stroke), then pushes the
// lid open with 0.1 N·m: the patches resist the lid slipping under them.
HoldRun HoldAndPush(double squeeze) {
  EnvParams p = QuietParams();
  p.randomization.lid_friction = false;
  p.init.lid_angle_range = 0;
  p.virtual_torque.mode = VirtualTorqueMode::kOn;
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
  env.Reset(4);
  ScriptedTwistParams sp;
  sp.squeeze = squeeze;
  sp.stroke = 0;
  ScriptedTwistController controller(scene, env.pregrasp(), sp);
  std::vector<double> obs(env.layout().obs_dim);
  double action[kNumHandJoints];
  HoldRun run;
  for (int t = 0; t < 48; ++t) {
    env.ObservationDouble(obs.data());
    controller.Act(env.layout(), obs.data(), action);
    if (t == 39)
      for (double f : env.virtual_torque()->normal_force())
        run.normal_force += f;
    if (t >= 40)
      env.mutable_data()->xfrc_applied[6 * scene.index().lid_body + 5] = 0.1;
    env.Step(action);
    if (t >= 40) run.patch_torque += env.virtual_torque()->patch_torque() / 8;
  }
  return run;
}

TEST(VirtualTorque, GrowsWithSqueeze) {
  // The patch load is MuJoCo's contact force, which a firmer squeeze raises
  // (the old taxel-based depth saturated at 1 mm whatever the squeeze).
  const HoldRun light = HoldAndPush(-0.002);
  const HoldRun firm = HoldAndPush(-0.008);
  EXPECT_GT(light.normal_force, 0.5);
  EXPECT_GT(firm.normal_force, 3 * light.normal_force)
      << "firm " << firm.normal_force << " N light " << light.normal_force;
  EXPECT_LT(light.patch_torque, 0.0);  // resists the push
  EXPECT_LT(firm.patch_torque, 1.5 * light.patch_torque)
      << "firm " << firm.patch_torque << " light " << light.patch_torque;
}

TEST(VirtualTorque, PatchForceEqualsMuJoCosNormalForce) {
  // Hertz depth δ = (F/k)^{2/3} gives back F in the soft-finger model.
  EnvParams p = QuietParams();
  p.virtual_torque.mode = VirtualTorqueMode::kOn;
  p.randomization.lid_friction = false;
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
  env.Reset(4);
  ScriptedTwistParams sp;
  ScriptedTwistController controller(scene, env.pregrasp(), sp);
  std::vector<double> obs(env.layout().obs_dim);
  double action[kNumHandJoints];
  int loaded = 0;
  for (int t = 0; t < 60; ++t) {
    env.ObservationDouble(obs.data());
    controller.Act(env.layout(), obs.data(), action);
    env.Step(action);
    const auto& contacts = env.virtual_torque()->soft_finger().contacts();
    for (int f = 0; f < kNumFingers; ++f) {
      const double mujoco = env.virtual_torque()->normal_force()[f];
      if (mujoco <= 0) continue;
      ++loaded;
      ASSERT_NEAR(contacts[f].normal_force, mujoco, 1e-6 * (1 + mujoco))
          << "step " << t << " finger " << f;
    }
  }
  EXPECT_GT(loaded, 20);
}

TEST(VirtualTorque, ModeSwitchAndDefaultPerVariant) {
  EXPECT_TRUE(ParseEnvConfig("virtual_torque: on\n").VirtualTorqueEnabled());
  EXPECT_FALSE(ParseEnvConfig("virtual_torque: off\n").VirtualTorqueEnabled());
  // auto (the default): on for the Tac2Motion variants, off for the baseline.
  for (const char* v : {"tac2motion", "cpr_rr", "crr_rr"})
    EXPECT_TRUE(ParseEnvConfig(std::string("reward:\n  variant: ") + v + "\n")
                    .VirtualTorqueEnabled())
        << v;
  EXPECT_FALSE(
      ParseEnvConfig("reward:\n  variant: baseline\n").VirtualTorqueEnabled());
  EXPECT_TRUE(ParseEnvConfig("reward:\n  variant: baseline\n"
                             "virtual_torque: on\n")
                  .VirtualTorqueEnabled());
  EXPECT_FALSE(ParseEnvConfig("virtual_torque:\n  mode: off\n"
                              "  max_torque: 0.2\n")
                   .VirtualTorqueEnabled());
  EXPECT_THROW(ParseEnvConfig("virtual_torque: maybe\n"),
               std::invalid_argument);
}

}  // namespace
}  // namespace t2m::sim
