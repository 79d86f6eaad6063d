// Self-describing policy files: the trainer embeds its config, the encoder
// file and the version; older files read as not self-describing; embedding
// a config refuses one of another observation size; the embedded encoder
// is the one the factory builds.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <fstream>
#include <sstream>

#include "point_mass_env.h"
#include "rl/policy_file.h"
#include "rl/ppo_trainer.h"
#include "rl/tactile_autoencoder.h"
#include "rl/tactile_encoder_factory.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "tiny_ppo.h"

namespace t2m::rl {
namespace {

// The registry's encoder, with rl/'s learned kinds provided (as main does).
std::shared_ptr<const sim::TactileEncoder> LearnedEncoder(
    const std::string& name, int taxels_per_finger) {
  ProvideLearnedTactileEncoders();
  return sim::MakeTactileEncoder(name, taxels_per_finger);
}

std::string Temp(const std::string& name) {
  return ::testing::TempDir() + "/policy_file_" + name;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PolicyFile, TheTrainersFilesCarryTheConfigAndTheEncoder) {
  const std::string encoder = Temp("encoder.pt");
  TactileAutoencoder autoencoder(2 * 5 * 8, 16, 4);  // k = 8 taxels
  SaveTactileAutoencoder(encoder, autoencoder, 8);
  const std::string config =
      "lid:\n  shape: hexagon\ntactile:\n  encoder: " + encoder +
      "\nppo:\n  num_envs: 4\n";
  PointMassEnv env(4);
  PpoTrainer trainer(env, TinyPpoParams());
  trainer.Iterate();
  trainer.set_policy_metadata(MakePolicyMetadata(config));
  const std::string policy = Temp("policy.pt");
  trainer.SaveCheckpoint(policy, false);
  const PolicyFileInfo info = ReadPolicyFile(policy);
  ASSERT_TRUE(info.self_describing());
  EXPECT_EQ(info.metadata.env_config, config);
  EXPECT_EQ(info.metadata.encoder_bytes, Slurp(encoder));
  EXPECT_EQ(info.metadata.toolkit_version, ToolkitVersion());
  EXPECT_EQ(info.metadata.toolkit_version.rfind("0.", 0), 0u);
  EXPECT_EQ(info.obs_dim, 6);
  EXPECT_EQ(info.iteration, 1);
  EXPECT_EQ(info.env_steps, 32);
  // The embedded encoder is the file's, with the encoder gone.
  std::remove(encoder.c_str());
  const auto embedded = LearnedEncoder(EmbeddedEncoderName(policy), 8);
  EXPECT_EQ(embedded->dim(), 4);
  EXPECT_THROW(LearnedEncoder(encoder, 8), std::runtime_error);
}

TEST(PolicyFile, OlderFilesAreNotSelfDescribingAndConvertChecksTheObservation) {
  PointMassEnv env(4);
  PpoTrainer trainer(env, TinyPpoParams());
  const std::string old_file = Temp("old.pt");
  trainer.SaveCheckpoint(old_file, false);  // no metadata set
  EXPECT_FALSE(ReadPolicyFile(old_file).self_describing());
  EXPECT_TRUE(ReadPolicyMetadata(old_file).empty());
  // The point mass observes 6 values; any lid config gives far more.
  try {
    EmbedPolicyConfig(old_file, "tactile:\n  encoder: pooled\n",
                      Temp("new.pt"));
    FAIL() << "embedded a config of another observation size";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("expects observations of 6 values"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(ReadPolicyFile(Temp("missing.pt")), std::runtime_error);
}

}  // namespace
}  // namespace t2m::rl
