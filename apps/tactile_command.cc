// `tac2motion tactile pretrain`: collect taxel readings from scripted and
// random rollouts, train the tactile autoencoder, save it for training and
// evaluation to load frozen (tactile.encoder: <file>).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/output_paths.h"
#include "common/request_limits.h"
#include "rl/tactile_autoencoder.h"
#include "rl/tactile_dataset.h"
#include "rl/tactile_pretraining.h"
#include "sim/task/env_config.h"

namespace t2m::apps {
namespace {

struct PretrainOptions {
  std::string config;
  std::vector<std::string> overrides;
  std::string out = "models/tactile_encoder.pt";
  rl::TactilePretrainParams params;
  bool force = false;
};

void RunPretrain(const PretrainOptions& o) {
  CheckOutputs({{"--out", o.out}}, {{"--config", o.config}});
  // Policies trained on an encoder see its embedding; replacing it silently
  // would feed them different observations of the same size.
  if (!o.force && std::filesystem::exists(o.out))
    throw std::invalid_argument(
        "'" + o.out +
        "' exists (policies trained on it depend on it); "
        "choose another --out or pass --force");
  sim::EnvParams env = o.config.empty()
                           ? sim::ParseEnvConfig("", o.overrides)
                           : sim::LoadEnvConfig(o.config, o.overrides);
  env.tactile.encoder = "pooled";  // collection reads raw taxels either way
  const torch::Tensor data = rl::CollectTactileDataset(env, o.params);
  rl::TactileAutoencoder model(1, 1, 1);
  const rl::TactilePretrainResult r =
      rl::PretrainTactileAutoencoder(data, o.params, model);
  rl::SaveTactileAutoencoder(o.out, model, env.scene.taxels_per_finger);
  std::printf(
      "tactile autoencoder: %d samples, %d -> %d -> %d; reconstruction MSE "
      "train %.5f test %.5f (predicting the mean: %.5f); wrote %s\n",
      r.samples, model->input_dim(), model->hidden(), model->latent(),
      r.train_mse, r.test_mse, r.mean_predictor_mse, o.out.c_str());
}

}  // namespace

void RegisterTactileCommands(CLI::App& app) {
  CLI::App* tactile = app.add_subcommand("tactile", "tactile embedding tools");
  tactile->require_subcommand(1);
  auto o = std::make_shared<PretrainOptions>();
  CLI::App* pre =
      tactile->add_subcommand("pretrain", "train the tactile autoencoder");
  pre->add_option("--config", o->config, "env config for the rollouts");
  pre->add_option("--set", o->overrides, "env override key=value");
  pre->add_option("--out", o->out, "output file (*.pt)");
  pre->add_option("--envs", o->params.envs, "rollout envs")
      ->check(CLI::Range(1, 4096));
  pre->add_option("--steps", o->params.steps, "rollout steps per env")
      ->check(CLI::Range(1, 100000));
  pre->add_option("--latent", o->params.latent, "embedding size")
      ->check(CLI::Range(1, common::kMaxThreads));
  pre->add_option("--epochs", o->params.epochs, "training epochs")
      ->check(CLI::Range(1, 10000));
  pre->add_option("--seed", o->params.seed, "seed")->check(Seed());
  pre->add_flag("--force", o->force, "overwrite an existing encoder file");
  pre->callback([o] { RunPretrain(*o); });
}

}  // namespace t2m::apps
