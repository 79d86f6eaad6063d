// The lid env: smoothing and clamping, termination at rho, timeouts,
// recovery from a physics blow-up and from full MuJoCo buffers, the lid
// hinge, the baseline distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/math_constants.h"
#include "sim/kinematics/grasp_pose.h"
#include "sim/sensing/tactile_encoder.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_env.h"
#include "tests/sim/task/quiet_params.h"

namespace t2m::sim {
namespace {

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

TEST(LidEnv, RefusesASceneCompiledFromOtherParameters) {
  EnvParams p = QuietParams();
  const Scene scene(p.scene);
  p.scene.lid.radius = 0.035;
  try {
    LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
    FAIL() << "a 40 mm scene ran as a 35 mm lid";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lid.radius: 0.04 vs 0.035"),
              std::string::npos)
        << e.what();
  }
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
  p.control.episode_seconds = 5 * p.PolicyDt();
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
  env.Reset(1);
  const double zero[kNumHandJoints] = {};
  StepResult r;
  for (int t = 0; t < 5; ++t) r = env.Step(zero);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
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
  EXPECT_STREQ(env.last_physics_failure(), "NaN or unstable state");
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(env.metrics().steps, 0);  // a fresh episode
  std::vector<double> obs(env.layout().obs_dim);
  env.ObservationDouble(obs.data());
  for (double v : obs) ASSERT_TRUE(std::isfinite(v));
  EXPECT_FALSE(env.Step(zero).physics_reset);
}

// Steps of seeded random actions from one reset: the physics resets and
// the final joint positions.
struct RandomEpisode {
  int physics_resets = 0;
  std::string last_failure;
  std::vector<double> qpos;
};
RandomEpisode RunRandomActions(const EnvParams& p, int steps) {
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
  env.Reset(4);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(-1, 1);
  double action[kNumHandJoints];
  RandomEpisode out;
  for (int t = 0; t < steps; ++t) {
    for (double& a : action) a = uniform(rng);
    if (env.Step(action).physics_reset) ++out.physics_resets;
  }
  out.qpos.assign(env.data()->qpos, env.data()->qpos + env.model()->nq);
  if (env.last_physics_failure()) out.last_failure = env.last_physics_failure();
  return out;
}

TEST(LidEnv, FullMujocoBuffersResetTheEpisode) {
  // 26 rows: above the 23 the pre-grasp's joint limits take, below the 37
  // this episode reaches once fingers touch the lid.
  EnvParams tiny = QuietParams();
  tiny.scene.max_contacts = 2;
  tiny.scene.max_constraint_rows = 26;
  const RandomEpisode episode = RunRandomActions(tiny, 200);
  EXPECT_GT(episode.physics_resets, 0);
  EXPECT_NE(episode.last_failure.find("buffer full (scene.max_"),
            std::string::npos)
      << episode.last_failure;
}

TEST(LidEnv, DefaultMujocoBuffersChangeNoStep) {
  // The smaller default buffers hold what the task needs: no reset, and
  // bit for bit the physics of buffers twice as large.
  EnvParams large = QuietParams();
  large.scene.max_contacts = 100;
  large.scene.max_constraint_rows = 400;
  const RandomEpisode ours = RunRandomActions(QuietParams(), 200);
  const RandomEpisode reference = RunRandomActions(large, 200);
  EXPECT_EQ(ours.physics_resets, 0);
  EXPECT_EQ(reference.physics_resets, 0);
  EXPECT_EQ(ours.qpos, reference.qpos);
}

// The lid hinge: a cap has no return spring (method.md, "The lid hinge").
TEST(LidHinge, ATurnedLidStaysWhereItWasLeft) {
  EnvParams p = QuietParams();
  p.randomization.lid_friction = false;
  const Scene scene(p.scene);
  DataPtr data = MakeData(scene.model());
  scene.Reset(scene.model(), data.get());
  // Three revolutions, released at rest, no hand contact (fingers open).
  data->qpos[scene.index().lid_qpos] = 3 * common::kTwoPi;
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
