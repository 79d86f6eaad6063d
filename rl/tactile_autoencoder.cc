#include "rl/tactile_autoencoder.h"

#include <torch/torch.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

#include "rl/learned_tactile_encoder.h"
#include "sim/control/scripted_twist.h"
#include "sim/task/batched_env.h"

namespace t2m::rl {
namespace {
constexpr int64_t kMagic = 0x7432'6D74'6165;  // "t2mtae"
}

void TactileFeatures(const sim::TactileReadings& r, float* out) {
  const size_t n = r.penetration.size();
  for (size_t i = 0; i < n; ++i) {
    out[2 * i] = static_cast<float>(r.penetration[i]);
    out[2 * i + 1] = static_cast<float>(
        std::min(r.distance[i], kTactileDistanceScale) / kTactileDistanceScale);
  }
}

TactileAutoencoderImpl::TactileAutoencoderImpl(int input_dim, int hidden,
                                               int latent)
    : input_dim_(input_dim), hidden_(hidden), latent_(latent) {
  encoder_ = register_module(
      "encoder", torch::nn::Sequential(
                     torch::nn::Linear(input_dim, hidden), torch::nn::ELU(),
                     torch::nn::Linear(hidden, latent), torch::nn::Tanh()));
  decoder_ = register_module(
      "decoder",
      torch::nn::Sequential(torch::nn::Linear(latent, hidden), torch::nn::ELU(),
                            torch::nn::Linear(hidden, input_dim)));
}

torch::Tensor CollectTactileDataset(const sim::EnvParams& env,
                                    const TactilePretrainParams& p) {
  auto scene = std::make_shared<const sim::Scene>(env.scene);
  // The samples are the raw readings, not the encoder's features, so the
  // cheapest built-in encoder serves.
  sim::BatchedEnv batch(scene, env, p.envs, p.threads, p.seed,
                        sim::MakeBuiltinTactileEncoder("pooled", 1));
  const int k = scene->taxels_per_finger();
  const int features = 2 * sim::kNumFingers * k;
  const sim::ObservationLayout& l = batch.layout();
  std::vector<std::unique_ptr<sim::ScriptedTwistController>> scripted;
  const sim::ControlContext context = sim::ControlContextFor(env);
  for (int i = 0; i < p.envs; ++i) {
    scripted.push_back(std::make_unique<sim::ScriptedTwistController>(
        *scene, batch.env(0).pregrasp()));
    scripted.back()->Reset(context);
  }
  std::mt19937 rng(static_cast<unsigned>(p.seed));
  std::uniform_real_distribution<float> uniform(-1, 1);
  torch::Tensor data = torch::empty({int64_t(p.envs) * p.steps, features});
  float* out = data.data_ptr<float>();
  std::vector<float> actions(p.envs * sim::kNumHandJoints);
  std::vector<double> obs(l.obs_dim), act(sim::kNumHandJoints);
  for (int t = 0; t < p.steps; ++t) {
    for (int i = 0; i < p.envs; ++i) {
      float* a = &actions[i * sim::kNumHandJoints];
      if (i % 2 == 0) {
        for (int j = 0; j < l.obs_dim; ++j)
          obs[j] = batch.buffers().obs[i * l.obs_dim + j];
        scripted[i]->Act(l, obs.data(), act.data());
        for (int j = 0; j < sim::kNumHandJoints; ++j)
          a[j] = static_cast<float>(act[j]);
      } else {
        for (int j = 0; j < sim::kNumHandJoints; ++j) a[j] = uniform(rng);
      }
    }
    batch.Step(actions.data());
    for (int i = 0; i < p.envs; ++i) {
      if (batch.buffers().terminated[i] || batch.buffers().truncated[i])
        scripted[i]->Reset(context);
      TactileFeatures(batch.env(i).tactile(),
                      out + (int64_t(t) * p.envs + i) * features);
    }
  }
  return data;
}

TactilePretrainResult PretrainTactileAutoencoder(const torch::Tensor& data,
                                                 const TactilePretrainParams& p,
                                                 TactileAutoencoder& model) {
  torch::manual_seed(p.seed);
  const int64_t n = data.size(0);
  const torch::Tensor order = torch::randperm(n, torch::kInt64);
  const int64_t n_test = std::max<int64_t>(1, n / 10);
  const torch::Tensor test = data.index_select(0, order.slice(0, 0, n_test));
  const torch::Tensor train = data.index_select(0, order.slice(0, n_test, n));
  model = TactileAutoencoder(int(data.size(1)), p.hidden, p.latent);
  torch::optim::Adam optimizer(model->parameters(), p.learning_rate);
  const int64_t m = train.size(0);
  for (int epoch = 0; epoch < p.epochs; ++epoch) {
    const torch::Tensor perm = torch::randperm(m, torch::kInt64);
    for (int64_t b = 0; b + p.minibatch <= m; b += p.minibatch) {
      const auto x = train.index_select(0, perm.slice(0, b, b + p.minibatch));
      const auto loss = torch::mse_loss(model->forward(x), x);
      optimizer.zero_grad();
      loss.backward();
      optimizer.step();
    }
  }
  torch::NoGradGuard no_grad;
  TactilePretrainResult r;
  r.samples = static_cast<int>(n);
  r.train_mse = torch::mse_loss(model->forward(train), train).item<double>();
  r.test_mse = torch::mse_loss(model->forward(test), test).item<double>();
  r.mean_predictor_mse =
      torch::mse_loss(train.mean(0, true).expand_as(test), test).item<double>();
  return r;
}

void SaveTactileAutoencoder(const std::string& path, TactileAutoencoder& model,
                            int k) {
  torch::serialize::OutputArchive archive;
  archive.write("meta", torch::tensor({kMagic, int64_t(model->input_dim()),
                                       int64_t(model->hidden()),
                                       int64_t(model->latent()), int64_t(k)},
                                      torch::kInt64));
  torch::serialize::OutputArchive weights;
  model->save(weights);
  archive.write("model", weights);
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  archive.save_to(tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "'");
  }
}

namespace {

TactileAutoencoder FromArchive(torch::serialize::InputArchive& archive,
                               const std::string& path, int k) {
  torch::Tensor meta;
  if (!archive.try_read("meta", meta) || meta.numel() != 5 ||
      meta[0].item<int64_t>() != kMagic)
    throw std::runtime_error("'" + path +
                             "' is not a tac2motion tactile encoder");
  if (meta[4].item<int64_t>() != k)
    throw std::runtime_error("tactile encoder '" + path + "' was trained for " +
                             std::to_string(meta[4].item<int64_t>()) +
                             " taxels per finger, the scene has " +
                             std::to_string(k));
  TactileAutoencoder model(int(meta[1].item<int64_t>()),
                           int(meta[2].item<int64_t>()),
                           int(meta[3].item<int64_t>()));
  try {
    torch::serialize::InputArchive weights;
    archive.read("model", weights);
    model->load(weights);
  } catch (const c10::Error& e) {
    throw std::runtime_error("tactile encoder '" + path +
                             "' is incomplete: " + e.what_without_backtrace());
  }
  model->eval();
  return model;
}

}  // namespace

TactileAutoencoder LoadTactileAutoencoder(const std::string& path, int k) {
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error&) {
    throw std::runtime_error("cannot read tactile encoder '" + path +
                             "': missing, truncated or corrupt");
  }
  return FromArchive(archive, path, k);
}

TactileAutoencoder LoadTactileAutoencoderFromBytes(const std::string& bytes,
                                                   const std::string& name,
                                                   int k) {
  torch::serialize::InputArchive archive;
  try {
    std::istringstream in(bytes);
    archive.load_from(in);
  } catch (const c10::Error&) {
    throw std::runtime_error("cannot read tactile encoder '" + name +
                             "': truncated or corrupt");
  }
  return FromArchive(archive, name, k);
}

}  // namespace t2m::rl
