// Demonstrations: parsing and returns of a demos.csv, and behaviour cloning
// that actually fits the demo actions (on the point-mass task).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "point_mass_env.h"
#include "rl/demo_dataset.h"
#include "rl/ppo_trainer.h"

namespace t2m::rl {
namespace {

std::string WriteDemos(const std::string& name, int obs, int state, int act,
                       const std::vector<std::vector<double>>& rows) {
  std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream out(path);
  out << "episode,step";
  for (int i = 0; i < obs; ++i) out << ",obs_" << i;
  for (int i = 0; i < state; ++i) out << ",state_" << i;
  for (int i = 0; i < act; ++i) out << ",act_" << i;
  out << ",reward,lid_delta,done\n";
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) out << (i ? "," : "") << r[i];
    out << "\n";
  }
  return path;
}

TEST(DemoDataset, DiscountedReturnsRestartAtEpisodeEnds) {
  // episode, step, obs(1), state(1), act(1), reward, lid_delta, done
  const std::string path = WriteDemos("demos_returns.csv", 1, 1, 1,
                                      {{0, 0, 0.1, 0.2, 0.5, 10, 0, 0},
                                       {0, 1, 0.1, 0.2, 2.0, 20, 0, 2},
                                       {1, 0, 0.3, 0.4, -0.5, 30, 0, 0},
                                       {1, 1, 0.3, 0.4, 0.0, 40, 0, 1}});
  const DemoDataset d = LoadDemos(path, 1, 1, 1, 0.5, 0.01);
  ASSERT_EQ(d.size(), 4);
  EXPECT_EQ(d.episodes, 2);
  EXPECT_NEAR(d.returns[0].item<float>(), 0.1 + 0.5 * 0.2, 1e-6);
  EXPECT_NEAR(d.returns[1].item<float>(), 0.2, 1e-6);
  EXPECT_NEAR(d.returns[2].item<float>(), 0.3 + 0.5 * 0.4, 1e-6);
  EXPECT_NEAR(d.returns[3].item<float>(), 0.4, 1e-6);
  EXPECT_FLOAT_EQ(d.actions[1][0].item<float>(), 1.0f);  // clamped to [-1, 1]
}

TEST(DemoDataset, SeveralFilesSeparatedByCommasAppendTheirEpisodes) {
  const std::string a = WriteDemos(
      "demos_a.csv", 1, 1, 1,
      {{0, 0, 0.1, 0.2, 0.5, 10, 0, 0}, {0, 1, 0.1, 0.2, 0.5, 20, 0, 2}});
  const std::string b =
      WriteDemos("demos_b.csv", 1, 1, 1, {{0, 0, 0.7, 0.8, -0.5, 30, 0, 1}});
  const DemoDataset d = LoadDemos(a + "," + b, 1, 1, 1, 0.5, 0.01);
  ASSERT_EQ(d.size(), 3);
  EXPECT_EQ(d.episodes, 2);
  EXPECT_NEAR(d.returns[0].item<float>(), 0.1 + 0.5 * 0.2, 1e-6);
  EXPECT_NEAR(d.returns[2].item<float>(), 0.3, 1e-6);  // b's own episode
  EXPECT_FLOAT_EQ(d.obs[2][0].item<float>(), 0.7f);
  // A bad file among them is named.
  try {
    LoadDemos(a + ",/nonexistent/demos.csv", 1, 1, 1, 0.5, 0.01);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/demos.csv"),
              std::string::npos);
  }
}

TEST(DemoDataset, RefusesNegativeIdsAndShuffledRows) {
  auto error = [](const std::vector<std::vector<double>>& rows) {
    const std::string path = WriteDemos("demos_bad_rows.csv", 1, 1, 1, rows);
    try {
      LoadDemos(path, 1, 1, 1, 0.5, 0.01);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error({{-1, 0, 0, 0, 0, 1, 0, 0}}).find("not a non-negative"),
            std::string::npos);
  EXPECT_NE(error({{1, 0, 0, 0, 0, 1, 0, 0}, {0, 0, 0, 0, 0, 1, 0, 0}})
                .find("recording order"),
            std::string::npos);
  EXPECT_NE(error({{0, 1, 0, 0, 0, 1, 0, 0}, {0, 0, 0, 0, 0, 1, 0, 0}})
                .find("out of order"),
            std::string::npos);
}

TEST(DemoDataset, RefusesDemosOfAnotherEnvWithAClearMessage) {
  const std::string path =
      WriteDemos("demos_dims.csv", 2, 2, 1, {{0, 0, 1, 2, 3, 4, 0.5, 1, 0, 2}});
  try {
    LoadDemos(path, 3, 2, 1, 0.99, 0.01);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(
        std::string(e.what()).find("record them with the same env config"),
        std::string::npos)
        << e.what();
  }
  EXPECT_THROW(LoadDemos("/nonexistent/demos.csv", 1, 1, 1, 0.99, 0.01),
               std::runtime_error);
  const std::string bad =
      WriteDemos("demos_nan.csv", 1, 1, 1, {{0, 0, 0.1, 0.2, 0.3}});
  EXPECT_THROW(LoadDemos(bad, 1, 1, 1, 0.99, 0.01), std::runtime_error);
}

TEST(WarmStart, ClonesTheDemoActionsAndFitsTheReturns) {
  PointMassEnv env(16);
  PpoParams p;
  p.actor_hidden = {64, 64};
  p.critic_hidden = {64, 64};
  p.threads = 1;
  p.num_envs = 16;
  p.horizon = 32;
  p.minibatch_size = 256;
  p.warm_start_epochs = 40;
  p.warm_start_batch = 128;
  PpoTrainer trainer(env, p);
  // A demonstrator that pushes along −obs[0:2] (saturating), with returns
  // that depend on the state.
  const int n = 1024;
  torch::manual_seed(3);
  DemoDataset demos;
  demos.obs = torch::randn({n, 6});
  demos.states = demos.obs.clone();
  demos.actions = torch::tanh(-2 * demos.obs.slice(1, 0, 2));
  demos.returns = -demos.obs.slice(1, 0, 2).norm(2, 1);
  demos.episodes = 8;
  const WarmStartStats s = trainer.WarmStart(demos);
  EXPECT_EQ(s.samples, n);
  EXPECT_GT(s.gradient_steps, 100);
  EXPECT_LT(s.actor_mse_after, 0.2 * s.actor_mse_before);
  EXPECT_LT(s.critic_mse_after, 0.5 * s.critic_mse_before);
  EXPECT_LT(s.actor_mse_after, 0.1);
}

}  // namespace
}  // namespace t2m::rl
