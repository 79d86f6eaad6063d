// The environment: smoothing and clamping, termination at ρ, determinism
// across thread counts, the scripted twist turns the lid, config errors.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "sim/batched_env.h"
#include "sim/env_config.h"
#include "sim/scripted_twist.h"

namespace t2m::sim {
namespace {

EnvParams QuietParams() {
  EnvParams p;
  p.randomization.action_noise = false;
  p.randomization.joint_noise = false;
  return p;
}

TEST(LidEnv, ActionSmoothingAndClampingMatchTheFormulas) {
  const EnvParams p = QuietParams();
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", scene.taxels_per_finger()));
  env.Reset(3);
  auto target = env.targets();
  double smoothed[kNumHandJoints] = {};
  double action[kNumHandJoints];
  for (int t = 0; t < 30; ++t) {
    for (int i = 0; i < kNumHandJoints; ++i) action[i] = (i % 2 ? 3.0 : -0.4);
    env.Step(action);
    for (int i = 0; i < kNumHandJoints; ++i) {
      const double a = std::clamp(action[i], -1.0, 1.0);
      smoothed[i] = 0.75 * a + 0.25 * smoothed[i];
      target[i] = std::clamp(target[i] + 0.1 * smoothed[i],
                             kHandJoints[i].lower, kHandJoints[i].upper);
      ASSERT_NEAR(env.targets()[i], target[i], 1e-12) << t << " " << i;
    }
  }
  // After 30 steps of +1 the odd joints sit at their upper limits.
  EXPECT_DOUBLE_EQ(env.targets()[1], kHandJoints[1].upper);
}

TEST(LidEnv, TerminatesExactlyAtRho) {
  EnvParams p = QuietParams();
  const Scene scene(p.scene);
  // Measure the current max taxel distance, then set ρ just above / at it.
  LidEnv probe(scene, p, MakeTactileEncoder("pooled", 8));
  const double zero[kNumHandJoints] = {};
  probe.Reset(5);
  probe.Step(zero);
  const double d = probe.tactile().MaxDistance();
  p.termination_distance = d;  // d ≥ ρ → terminate
  LidEnv at(scene, p, MakeTactileEncoder("pooled", 8));
  at.Reset(5);
  EXPECT_TRUE(at.Step(zero).terminated);
  p.termination_distance = d * 1.0001;
  LidEnv below(scene, p, MakeTactileEncoder("pooled", 8));
  below.Reset(5);
  EXPECT_FALSE(below.Step(zero).terminated);
}

TEST(LidEnv, TimeoutIsFlaggedApartFromFailure) {
  EnvParams p = QuietParams();
  p.control.max_episode_steps = 5;
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
  env.Reset(1);
  const double zero[kNumHandJoints] = {};
  StepResult r;
  for (int t = 0; t < 5; ++t) r = env.Step(zero);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
}

std::vector<float> Trajectory(int threads) {
  EnvParams p;  // randomization on: it must be seeded per env
  auto scene = std::make_shared<const Scene>(p.scene);
  BatchedEnv batch(scene, p, 6, threads, 42);
  std::vector<float> actions(6 * kNumHandJoints), out;
  for (int t = 0; t < 40; ++t) {
    for (size_t i = 0; i < actions.size(); ++i)
      actions[i] = static_cast<float>(std::sin(0.3 * t + 0.7 * i));
    batch.Step(actions.data());
    out.insert(out.end(), batch.buffers().obs.begin(),
               batch.buffers().obs.end());
    out.insert(out.end(), batch.buffers().reward.begin(),
               batch.buffers().reward.end());
  }
  return out;
}

TEST(BatchedEnv, SameSeedIsBitIdenticalForOneAndTwoThreads) {
  const auto one = Trajectory(1), two = Trajectory(2);
  ASSERT_EQ(one.size(), two.size());
  for (size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i], two[i]) << i;
}

TEST(BatchedEnv, LayoutAndBuffersHaveTheDocumentedSizes) {
  EnvParams p;
  auto scene = std::make_shared<const Scene>(p.scene);
  BatchedEnv batch(scene, p, 3, 1, 0);
  const ObservationLayout& l = batch.layout();
  EXPECT_EQ(l.obs_dim, 3 * 22 + 15 + 3);  // q, q̇, q^d, pooled z, lid centre
  EXPECT_EQ(l.state_dim, l.obs_dim + 3 + 15 + 40 + 48 + 5);
  EXPECT_EQ(batch.buffers().obs.size(), 3u * l.obs_dim);
  EXPECT_EQ(batch.buffers().state.size(), 3u * l.state_dim);
}

TEST(BatchedEnv, NanActionsNeverCrashTheBatch) {
  EnvParams p = QuietParams();
  auto scene = std::make_shared<const Scene>(p.scene);
  BatchedEnv batch(scene, p, 2, 2, 0);
  std::vector<float> actions(2 * kNumHandJoints, std::nanf(""));
  for (int t = 0; t < 5; ++t) batch.Step(actions.data());
  for (float v : batch.buffers().obs) ASSERT_TRUE(std::isfinite(v));
}

// The pruned nearest-guide search equals the brute-force minimum.
TEST(Tactile, NearestGuideSearchMatchesBruteForce) {
  const Scene scene(SceneParams{});
  const mjModel* m = scene.model();
  DataPtr d = MakeData(m);
  TactileReadings r;
  r.Resize(scene.taxels_per_finger());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    scene.Reset(m, d.get());
    for (int i = 0; i < kNumHandJoints; ++i)
      d->qpos[scene.index().joint_qpos[i]] =
          kHandJoints[i].lower +
          u(rng) * (kHandJoints[i].upper - kHandJoints[i].lower);
    d->qpos[scene.index().lid_qpos] = 6 * u(rng);
    mj_kinematics(m, d.get());
    ComputeTactile(scene, m, d.get(), 0.005, r);
    for (size_t t = 0; t < scene.index().taxel_site.size(); ++t) {
      double best = INFINITY;
      for (int g : scene.index().guide_site)
        best = std::min(
            best,
            PointBoxDistance(d->site_xpos + 3 * scene.index().taxel_site[t],
                             d->site_xpos + 3 * g, d->site_xmat + 9 * g,
                             m->site_size + 3 * g));
      ASSERT_EQ(r.distance[t], best) << trial << " " << t;
    }
  }
}

TEST(LidEnv, PhysicsBlowUpResetsTheEpisode) {
  const EnvParams p = QuietParams();
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
  env.Reset(2);
  const double zero[kNumHandJoints] = {};
  env.Step(zero);
  env.mutable_data()->qvel[scene.index().joint_dof[0]] = 1e9;  // blow up
  const StepResult r = env.Step(zero);
  EXPECT_TRUE(r.physics_reset);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(env.metrics().steps, 0);  // a fresh episode
  std::vector<double> obs(env.layout().obs_dim);
  env.ObservationDouble(obs.data());
  for (double v : obs) ASSERT_TRUE(std::isfinite(v));
  EXPECT_FALSE(env.Step(zero).physics_reset);
}

// A scripted squeeze-and-rotate motion turns the lid the opening way.
class ScriptedTwist : public ::testing::TestWithParam<LidShape> {};

TEST_P(ScriptedTwist, TurnsTheLidInTheOpeningDirection) {
  EnvParams p = QuietParams();
  p.scene.lid.shape = GetParam();
  p.randomization.lid_friction = false;
  p.init.lid_angle_range = 0;  // the script's grasps are solved at angle 0
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
  env.Reset(11);
  ScriptedTwistController controller(scene, env.pregrasp());
  std::vector<double> obs(env.layout().obs_dim);
  double action[kNumHandJoints];
  double rr = 0;
  for (int t = 0; t < 240; ++t) {
    env.ObservationDouble(obs.data());
    controller.Act(env.layout(), obs.data(), action);
    const StepResult r = env.Step(action);
    ASSERT_FALSE(r.terminated) << "step " << t;
    rr += r.reward.terms[kTermRotation];
  }
  // Zero actions turn it by ~0.01 rad; four strokes of 0.35 rad at least 0.2.
  EXPECT_GT(env.metrics().lid_rotation, 0.2) << LidShapeName(GetParam());
  EXPECT_GT(rr, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ScriptedTwist,
                         ::testing::Values(LidShape::kCylinder,
                                           LidShape::kSquare,
                                           LidShape::kHexagon));

TEST(EnvConfig, UnknownKeysAndBadValuesNameTheKey) {
  auto error = [](const std::string& yaml, std::vector<std::string> sets = {}) {
    try {
      ParseEnvConfig(yaml, sets, "test.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("lid:\n  radius: 0.09\n").find("lid.radius"),
            std::string::npos);
  EXPECT_NE(error("lid:\n  radios: 0.04\n").find("unknown key 'lid.radios'"),
            std::string::npos);
  EXPECT_NE(error("reward:\n  variant: best\n").find("reward.variant"),
            std::string::npos);
  EXPECT_NE(error("control:\n  ema: abc\n").find("control.ema"),
            std::string::npos);
  EXPECT_NE(error("", {"control.substeps=0"}).find("control.substeps"),
            std::string::npos);
  const EnvParams ok =
      ParseEnvConfig("lid:\n  shape: hexagon\nreward:\n  variant: baseline\n",
                     {"lid.radius=0.035"});
  EXPECT_EQ(ok.scene.lid.shape, LidShape::kHexagon);
  EXPECT_EQ(ok.reward.variant, RewardVariant::kBaseline);
  EXPECT_DOUBLE_EQ(ok.scene.lid.radius, 0.035);
}

TEST(EnvConfig, KeysThatAreNotNamesAreInvalidArguments) {
  // Found by tests/fuzz/env_config_fuzzer: yaml-cpp's bad conversion used
  // to escape as another exception type.
  for (const char* text :
       {"\n? :\n", "? [a, b]\n: 1\n", "lid:\n  ? {x: 1}\n  : 2\n"})
    EXPECT_THROW(ParseEnvConfig(text), std::invalid_argument) << text;
}

TEST(EnvConfig, ARunsConfigWithItsPpoSectionIsAnEnvConfig) {
  const EnvParams p = ParseEnvConfig(
      "ppo:\n  num_envs: 4\nlid:\n  radius: 0.035\nvirtual_torque: off\n");
  EXPECT_DOUBLE_EQ(p.scene.lid.radius, 0.035);
  EXPECT_FALSE(p.VirtualTorqueEnabled());
}

TEST(EnvConfig, ForLidAppliesTheShapeLastAndDefaultsWithoutAFile) {
  const EnvParams p = LoadEnvConfigForLid(
      "", {"lid.shape=square", "lid.radius=0.035"}, "hexagon");
  EXPECT_EQ(p.scene.lid.shape, LidShape::kHexagon);
  EXPECT_DOUBLE_EQ(p.scene.lid.radius, 0.035);
  EXPECT_DOUBLE_EQ(p.PolicyDt(), p.scene.timestep * p.control.substeps);
  EXPECT_THROW(LoadEnvConfigForLid("", {}, "octagon"), std::invalid_argument);
}

TEST(EnvConfig, ShippedConfigsLoad) {
  for (const char* name :
       {"tac2motion_cylinder", "cpr_rr_cylinder", "crr_rr_cylinder",
        "baseline_cylinder", "tac2motion_square", "tac2motion_hexagon"}) {
    const std::string path =
        std::string(T2M_SOURCE_DIR) + "/configs/" + name + ".yaml";
    EXPECT_NO_THROW(LoadEnvConfig(path)) << path;
  }
  EXPECT_THROW(LoadEnvConfig("/nonexistent.yaml"), std::invalid_argument);
}

}  // namespace
}  // namespace t2m::sim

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

namespace t2m::sim {
namespace {

// The lid hinge: a cap has no return spring (method.md, "The lid hinge").
TEST(LidHinge, ATurnedLidStaysWhereItWasLeft) {
  EnvParams p = QuietParams();
  p.randomization.lid_friction = false;
  const Scene scene(p.scene);
  DataPtr data = MakeData(scene.model());
  scene.Reset(scene.model(), data.get());
  // Three revolutions, released at rest, no hand contact (fingers open).
  data->qpos[scene.index().lid_qpos] = 3 * 6.283185307179586;
  mj_forward(scene.model(), data.get());
  const double start = scene.LidAngle(data.get());
  for (int i = 0; i < 240; ++i) mj_step(scene.model(), data.get());  // 2 s
  // The old 0.005 N·m/rad spring unwound it (0.094 N·m against 0.02 N·m).
  EXPECT_NEAR(scene.LidAngle(data.get()), start, 2e-3);
  EXPECT_EQ(scene.model()->jnt_stiffness[scene.index().lid_joint], 0.0);
}

TEST(LidHinge, AStiffLidHasNoPreloadAtReset) {
  EnvParams p = QuietParams();
  p.scene.lid.stiffness = 0.005;
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
  const int dof = scene.index().lid_dof;
  int nonzero_start = 0;
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    env.Reset(seed);
    nonzero_start += std::abs(env.lid_start_angle()) > 0.1 ? 1 : 0;
    EXPECT_DOUBLE_EQ(env.model()->qpos_spring[scene.index().lid_qpos],
                     env.lid_start_angle());
    // qfrc_passive holds spring + damping; the lid is at rest at reset.
    EXPECT_NEAR(env.data()->qfrc_passive[dof], 0.0, 1e-12) << seed;
  }
  EXPECT_GE(nonzero_start, 6);  // the start angle is really randomized
}

// The baseline's fingertip term: pad to the nearest guide centre.
TEST(BaselineDistance, FallsAsAPadMovesOffTheRim) {
  EnvParams p = QuietParams();
  const Scene scene(p.scene);
  DataPtr data = MakeData(scene.model());
  scene.Reset(scene.model(), data.get());
  const int g = scene.index().guide_site[3];
  const double* c = data->site_xpos + 3 * g;
  const double* lid = data->xpos + 3 * scene.index().lid_body;
  const double rx = c[0] - lid[0], ry = c[1] - lid[1];
  const double r = std::hypot(rx, ry);
  double previous = INFINITY;
  std::vector<double> values;
  for (double off = 0.0; off <= 0.0301; off += 0.005) {
    const double point[3] = {c[0] + off * rx / r, c[1] + off * ry / r, c[2]};
    const double d =
        NearestCentreDistance(point, data->site_xpos, scene.index().guide_site);
    EXPECT_NEAR(d, off, 1e-9);
    const double term = BaselineFingertipDistanceReward({d, d, d, d, d});
    EXPECT_LE(term, previous + 1e-12) << off;
    previous = term;
    values.push_back(term);
  }
  EXPECT_NEAR(values.front(), 5 * 2.0, 1e-12);       // capped on the rim
  EXPECT_NEAR(values.back(), 5 * 0.1 / 0.09, 1e-9);  // 3 cm off: 0.1/0.09
  EXPECT_LT(values.back(), 0.6 * values.front());
  // In the env the pads at the pre-grasp are a few mm from a guide centre.
  std::array<double, kNumFingers> pads;
  PadGuideDistances(scene, data.get(), pads);
  for (double v : pads) EXPECT_GT(v, 0.0);
}

TEST(BaselineDistance, WeightsAreParameters) {
  const EnvParams p = ParseEnvConfig(
      "reward:\n  variant: baseline\n  baseline_distance: 1.0\n"
      "  baseline_pose: 3.0\n");
  EXPECT_EQ(p.reward.baseline_distance, 1.0);
  EXPECT_EQ(p.reward.baseline_pose, 3.0);
  RewardInputs in;
  const double zeros[kNumHandJoints] = {};
  in.action = in.torque = in.joint_delta = in.joint_velocity = zeros;
  in.tip_distance = {0, 0, 0, 0, 0};
  RewardBreakdown out;
  ComputeReward(p.reward, in, out);
  EXPECT_NEAR(out.weighted[kTermBaselineDistance], 1.0 * 10.0, 1e-12);
  RewardWeights defaults;
  defaults.variant = RewardVariant::kBaseline;
  ComputeReward(defaults, in, out);
  EXPECT_NEAR(out.weighted[kTermBaselineDistance], 2.5 * 10.0, 1e-12);
}

}  // namespace
}  // namespace t2m::sim
