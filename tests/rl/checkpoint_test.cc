// Checkpoints: identical actions after a round trip, bit-for-bit resume,
// and clear refusals of truncated or mismatched files.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <sys/resource.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "flat_parameters.h"
#include "point_mass_env.h"
#include "rl/policy_controller.h"
#include "rl/ppo_trainer.h"
#include "tiny_ppo.h"

namespace t2m::rl {
namespace {

PpoParams TinyParams() {
  PpoParams p = TinyPpoParams();
  p.checkpoint_every = 2;
  p.seed = 5;
  return p;
}

std::string Temp(const std::string& name) {
  return ::testing::TempDir() + "/" + name;
}

TEST(Checkpoint, RoundTripGivesIdenticalActions) {
  PointMassEnv env(4);
  PpoTrainer trainer(env, TinyParams());
  for (int i = 0; i < 3; ++i) trainer.Iterate();
  const std::string path = Temp("t2m_policy.pt");
  trainer.SaveCheckpoint(path, false);
  PolicyController controller(path, 6);
  sim::ObservationLayout layout;
  layout.obs_dim = 6;
  const double obs[6] = {0.1, -0.2, 0.3, 0.0, 0.25, -0.4};
  double action[2];
  controller.Act(layout, obs, action);
  // The same computation on the trainer's model.
  std::vector<float> x(obs, obs + 6);
  auto& norms = const_cast<Normalizers&>(trainer.normalizers());
  norms.obs.Normalize(x.data(), 1, 10.0f);
  torch::NoGradGuard no_grad;
  const auto mean = trainer.model()->Mean(torch::from_blob(x.data(), {1, 6}));
  for (int i = 0; i < 2; ++i)
    EXPECT_EQ(static_cast<float>(action[i]),
              std::clamp(mean[0][i].item<float>(), -1.0f, 1.0f));
  std::remove(path.c_str());
}

TEST(Checkpoint, InferenceClipsLikeTraining) {
  // A non-default ppo.obs_clip is stored and used by the policy controller
  // (it used to clip at a hard-coded 10).
  PpoParams params = TinyParams();
  params.obs_clip = 0.5;
  PointMassEnv env(4);
  PpoTrainer trainer(env, params);
  trainer.Iterate();
  EXPECT_EQ(trainer.normalizers().obs_clip, 0.5);
  const std::string path = Temp("t2m_clip.pt");
  trainer.SaveCheckpoint(path, false);
  PolicyController controller(path, 6);
  EXPECT_EQ(controller.obs_clip(), 0.5);
  sim::ObservationLayout layout;
  layout.obs_dim = 6;
  // Far beyond the clip in normalized units: both must act as the clip.
  const auto& n = trainer.normalizers().obs;
  double far[6], at_clip[6], beyond[6];
  for (int i = 0; i < 6; ++i) {
    const double sd = std::sqrt(n.var()[i] + 1e-8);
    far[i] = n.mean()[i] + 100 * sd;
    beyond[i] = n.mean()[i] + 5 * sd;     // clipped at 0.5, not at 10
    at_clip[i] = n.mean()[i] + 0.6 * sd;  // just past the clip
  }
  double a_far[2], a_beyond[2], a_clip[2];
  controller.Act(layout, far, a_far);
  controller.Act(layout, beyond, a_beyond);
  controller.Act(layout, at_clip, a_clip);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(a_far[i], a_clip[i], 1e-5);
    EXPECT_NEAR(a_beyond[i], a_clip[i], 1e-5);
  }
  std::remove(path.c_str());
}

TEST(Checkpoint, ResumeContinuesBitForBit) {
  PointMassEnv env_a(4);
  PpoTrainer a(env_a, TinyParams());
  for (int i = 0; i < 4; ++i) a.Iterate();

  const std::string path = Temp("t2m_resume.pt");
  {
    PointMassEnv env_b(4);
    PpoTrainer b(env_b, TinyParams());
    for (int i = 0; i < 2; ++i) b.Iterate();
    b.SaveCheckpoint(path);
  }
  PointMassEnv env_c(4);
  PpoTrainer c(env_c, TinyParams());
  c.LoadCheckpoint(path);
  EXPECT_EQ(c.iteration(), 2);
  for (int i = 0; i < 2; ++i) c.Iterate();
  EXPECT_EQ(FlatParameters(a.model()), FlatParameters(c.model()));
  std::remove(path.c_str());
}

TEST(Checkpoint, RefusesTruncatedAndMismatchedFiles) {
  PointMassEnv env(4);
  PpoTrainer trainer(env, TinyParams());
  trainer.Iterate();
  const std::string path = Temp("t2m_ckpt.pt"), cut = Temp("t2m_cut.pt");
  trainer.SaveCheckpoint(path);
  {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  try {
    PolicyController bad(cut, 6);
    FAIL() << "truncated checkpoint accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos)
        << e.what();
  }
  try {
    PolicyController wrong(path, 109);
    FAIL() << "mismatched checkpoint accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("expects observations of 6"),
              std::string::npos)
        << e.what();
  }
  // A trainer with other layer sizes refuses it too, naming both shapes.
  PpoParams other = TinyParams();
  other.actor_hidden = {32};
  PpoTrainer different(env, other);
  try {
    different.LoadCheckpoint(path);
    FAIL() << "mismatched layers accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("actor [16]"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
  std::remove(cut.c_str());
}

TEST(Checkpoint, ResumeContinuesTheEpisodeReturn) {
  // metrics.csv's episode_return used to restart from 0 after a resume.
  // Episodes last 100 steps: reset rollouts every 16 × 8 = 128 steps.
  PpoParams params = TinyParams();
  params.checkpoint_every = 16;
  PointMassEnv env_a(4);
  PpoTrainer a(env_a, params);
  std::vector<double> straight;
  for (int i = 0; i < 32; ++i) straight.push_back(a.Iterate().episode_return);
  const std::string path = Temp("t2m_return.pt");
  {
    PointMassEnv env_b(4);
    PpoTrainer b(env_b, params);
    for (int i = 0; i < 16; ++i) b.Iterate();
    b.SaveCheckpoint(path);
  }
  ASSERT_NE(straight[15], 0.0) << "no episode finished in 16 iterations";
  PointMassEnv env_c(4);
  PpoTrainer c(env_c, params);
  c.LoadCheckpoint(path);
  for (int i = 16; i < 32; ++i)
    EXPECT_EQ(c.Iterate().episode_return, straight[i]) << "iteration " << i;
  std::remove(path.c_str());
}

TEST(Checkpoint, FlippedBytesAreCorrupt) {
  PointMassEnv env(4);
  PpoTrainer trainer(env, TinyParams());
  trainer.Iterate();
  const std::string path = Temp("t2m_flip.pt"), bad = Temp("t2m_flipped.pt");
  trainer.SaveCheckpoint(path, false);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  // Flip one byte inside each stored tensor region in turn until loading
  // notices; every flip inside tensor data must be caught.
  int caught = 0, loaded_wrong = 0;
  for (size_t at = bytes.size() / 4; at < bytes.size() * 3 / 4;
       at += bytes.size() / 16) {
    std::string copy = bytes;
    copy[at] = static_cast<char>(copy[at] ^ 0x5A);
    std::ofstream(bad, std::ios::binary) << copy;
    try {
      PolicyController controller(bad, 6);
      // Loaded: then the weights it holds must be the saved ones (the flip
      // hit archive metadata that does not change them).
      sim::ObservationLayout layout;
      layout.obs_dim = 6;
      const double obs[6] = {0.1, -0.2, 0.3, 0.0, 0.25, -0.4};
      double x[2], y[2];
      PolicyController good(path, 6);
      controller.Act(layout, obs, x);
      good.Act(layout, obs, y);
      if (x[0] != y[0] || x[1] != y[1]) ++loaded_wrong;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.find("corrupt") != std::string::npos ||
                  what.find("truncated") != std::string::npos)
          << what;
      ++caught;
    }
  }
  EXPECT_EQ(loaded_wrong, 0);
  EXPECT_GT(caught, 0);
  std::remove(path.c_str());
  std::remove(bad.c_str());
}

TEST(Checkpoint, NeverWritesNonFiniteWeights) {
  PointMassEnv env(4);
  PpoTrainer trainer(env, TinyParams());
  trainer.Iterate();
  const std::string path = Temp("t2m_nan.pt");
  trainer.SaveCheckpoint(path, false);
  {
    torch::NoGradGuard no_grad;
    trainer.model()->parameters()[0].view(-1)[0] = NAN;
  }
  EXPECT_FALSE(ParametersFinite(trainer.model()));
  try {
    trainer.SaveCheckpoint(path, false);
    FAIL() << "non-finite weights written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos);
  }
  EXPECT_NO_THROW(PolicyController(path, 6));  // the previous file is intact
  std::remove(path.c_str());
}

TEST(Checkpoint, AFullDiskKeepsThePreviousCheckpoint) {
  PointMassEnv env(4);
  PpoParams params = TinyParams();
  params.actor_hidden = params.critic_hidden = {256};  // a file of ~1 MB
  PpoTrainer trainer(env, params);
  trainer.Iterate();
  const std::string dir = Temp("t2m_full");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/checkpoint.pt";
  trainer.SaveCheckpoint(path);
  const auto size = std::filesystem::file_size(path);
  trainer.Iterate();
  // A file-size limit makes the next write fail as a full disk would.
  struct rlimit old_limit;
  getrlimit(RLIMIT_FSIZE, &old_limit);
  signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old_limit;
  small.rlim_cur = size / 4;
  setrlimit(RLIMIT_FSIZE, &small);
  std::string error;
  try {
    trainer.SaveCheckpoint(path);
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old_limit);
  EXPECT_NE(error.find("the previous checkpoint is kept"), std::string::npos)
      << error;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string(), "checkpoint.pt")
        << "temporary left behind";
  PointMassEnv env2(4);
  PpoTrainer resumed(env2, params);
  EXPECT_NO_THROW(resumed.LoadCheckpoint(path));
  EXPECT_EQ(resumed.iteration(), 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace t2m::rl
