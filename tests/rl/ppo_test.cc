// PPO learns a small MuJoCo task within a bounded number of steps, and the
// train config parses and rejects bad keys.
#include <gtest/gtest.h>

#include <cstdio>

#include "point_mass_env.h"
#include "rl/ppo_trainer.h"
#include "rl/train_config.h"

namespace t2m::rl {
namespace {

PpoParams SmallParams() {
  PpoParams p;
  p.actor_hidden = {64, 64};
  p.critic_hidden = {64, 64};
  p.num_envs = 32;
  p.horizon = 32;
  p.minibatch_size = 512;
  p.mini_epochs = 4;
  p.learning_rate = 3e-3;
  p.reward_scale = 1.0;
  p.critic_coef = 2.0;
  p.checkpoint_every = 1000;
  p.threads = 1;
  p.seed = 3;
  return p;
}

// Both trainers: synchronous, and overlapped (one iteration of policy lag).
TEST(Ppo, LearnsToReachATarget) {
  for (bool overlap : {false, true}) {
    PointMassEnv env(32);
    PpoParams params = SmallParams();
    params.overlap = overlap;
    PpoTrainer trainer(env, params);
    double first = 0, last = 0;
    for (int i = 0; i < 90; ++i) {  // 90 × 1024 ≈ 92k steps
      const IterationStats s = trainer.Iterate();
      if (i == 4) first = s.episode_return;
      last = s.episode_return;
    }
    // Random actions: about −45 per 100-step episode; reaching and holding
    // the target gives better than −20.
    const char* mode = overlap ? "overlapped" : "synchronous";
    EXPECT_LT(first, -30.0) << mode;
    EXPECT_GT(last, -20.0) << mode << ", first " << first;
    std::printf("%s: episode return %.1f after 5 iterations, %.1f after 90\n",
                mode, first, last);
  }
}

TEST(TrainConfig, PpoKeysAndOverrides) {
  const TrainConfig c = ParseTrainConfig(
      "lid:\n  shape: square\nppo:\n  horizon: 4\n  actor_hidden: [32, 16]\n",
      {"ppo.num_envs=8", "ppo.minibatch_size=16", "lid.radius=0.035"});
  EXPECT_EQ(c.ppo.horizon, 4);
  EXPECT_EQ(c.ppo.num_envs, 8);
  EXPECT_EQ(c.ppo.actor_hidden, (std::vector<int>{32, 16}));
  EXPECT_EQ(c.env.scene.lid.shape, sim::LidShape::kSquare);
  EXPECT_DOUBLE_EQ(c.env.scene.lid.radius, 0.035);
  auto error = [](const std::string& yaml,
                  const std::vector<std::string>& sets = {}) {
    try {
      ParseTrainConfig(yaml, sets, "t.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("ppo:\n  horizn: 4\n").find("ppo.horizn"), std::string::npos);
  EXPECT_NE(error("", {"ppo.gamma=2"}).find("ppo.gamma"), std::string::npos);
  EXPECT_NE(error("ppo:\n  clip: abc\n").find("ppo.clip"), std::string::npos);
  EXPECT_NE(error("lid:\n  radius: 1\n").find("lid.radius"), std::string::npos);
  // Parsed but never read before: now an error that names the real key.
  EXPECT_NE(error("ppo:\n  tactile_encoder: x.pt\n").find("tactile.encoder"),
            std::string::npos);
  EXPECT_NE(error("ppo:\n  horizon: 4\n  horizon: 8\n").find("duplicate"),
            std::string::npos);
  EXPECT_NE(error("", {"ppo.init_log_std=.nan"}).find("finite"),
            std::string::npos);
  EXPECT_NE(error("", {"ppo.actor_hidden=[200000]"}).find("8192"),
            std::string::npos);
}

}  // namespace
}  // namespace t2m::rl
