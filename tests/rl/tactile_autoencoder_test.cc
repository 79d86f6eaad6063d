// The tactile autoencoder learns to reconstruct real taxel readings, and the
// frozen plain-C++ encoder used by the env equals the libtorch one.
#include "rl/tactile_autoencoder.h"
#include "rl/tactile_dataset.h"
#include "rl/tactile_pretraining.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdio>

#include "rl/learned_tactile_encoder.h"
#include "rl/tactile_encoder_factory.h"
#include "sim/sensing/tactile_encoder_registry.h"

namespace t2m::rl {
namespace {

// The registry's encoder, with rl/'s learned kinds provided (as main does).
std::shared_ptr<const sim::TactileEncoder> LearnedEncoder(
    const std::string& name, int taxels_per_finger) {
  ProvideLearnedTactileEncoders();
  return sim::MakeTactileEncoder(name, taxels_per_finger);
}

TEST(TactileAutoencoder, LearnsAndRoundTrips) {
  sim::EnvParams env;
  TactilePretrainParams p;
  p.envs = 4;
  p.steps = 150;
  p.epochs = 25;
  p.minibatch = 64;
  p.threads = 1;
  const torch::Tensor data = CollectTactileDataset(env, p);
  ASSERT_EQ(data.size(0), 600);
  ASSERT_EQ(data.size(1), 2 * 5 * 8);
  TactileAutoencoder model(1, 1, 1);
  const TactilePretrainResult r = PretrainTactileAutoencoder(data, p, model);
  EXPECT_LT(r.test_mse, 0.3 * r.mean_predictor_mse)
      << "test " << r.test_mse << " vs mean predictor " << r.mean_predictor_mse;

  const std::string path = ::testing::TempDir() + "/t2m_tae.pt";
  SaveTactileAutoencoder(path, model, 8);
  TactileAutoencoder loaded = LoadTactileAutoencoder(path, 8);
  const auto encoder = LearnedEncoder(path, 8);
  EXPECT_EQ(encoder->dim(), p.latent);
  // A reading with some taxels touching.
  sim::TactileReadings readings;
  readings.Resize(8);
  for (int t = 0; t < 40; ++t) readings.distance[t] = 0.0005 * t;
  sim::TactileFromDistances(0.005, readings);
  std::vector<double> z(encoder->dim());
  encoder->Encode(readings, z.data());
  std::vector<float> x(80);
  TactileFeatures(readings, x.data());
  torch::NoGradGuard no_grad;
  const auto reference = loaded->Encode(torch::from_blob(x.data(), {1, 80}));
  for (int j = 0; j < encoder->dim(); ++j)
    EXPECT_NEAR(z[j], reference[0][j].item<float>(), 1e-5);
  EXPECT_THROW(LoadTactileAutoencoder(path, 4), std::runtime_error);  // other k
  std::remove(path.c_str());
  EXPECT_THROW(LearnedEncoder("/nonexistent/encoder.pt", 8),
               std::runtime_error);
}

}  // namespace
}  // namespace t2m::rl
