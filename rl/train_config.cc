#include "rl/train_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/config_bindings.h"
#include "sim/task/env_config.h"

namespace t2m::rl {
namespace {

using Bindings = common::ConfigBindings<PpoParams>;

// Every key of the `ppo:` section, as "ppo.<member>".
Bindings MakePpoBindings() {
  Bindings b;
  b.Member("ppo.actor_hidden", &PpoParams::actor_hidden);
  b.Member("ppo.critic_hidden", &PpoParams::critic_hidden);
  b.Member("ppo.init_log_std", &PpoParams::init_log_std);
  b.Member("ppo.num_envs", &PpoParams::num_envs);
  b.Member("ppo.horizon", &PpoParams::horizon);
  b.Member("ppo.mini_epochs", &PpoParams::mini_epochs);
  b.Member("ppo.minibatch_size", &PpoParams::minibatch_size);
  b.Member("ppo.learning_rate", &PpoParams::learning_rate);
  b.Member("ppo.adaptive_lr", &PpoParams::adaptive_lr);
  b.Member("ppo.kl_threshold", &PpoParams::kl_threshold);
  b.Member("ppo.gamma", &PpoParams::gamma);
  b.Member("ppo.lambda", &PpoParams::lambda);
  b.Member("ppo.clip", &PpoParams::clip);
  b.Member("ppo.critic_coef", &PpoParams::critic_coef);
  b.Member("ppo.entropy_coef", &PpoParams::entropy_coef);
  b.Member("ppo.bounds_coef", &PpoParams::bounds_coef);
  b.Member("ppo.grad_norm", &PpoParams::grad_norm);
  b.Member("ppo.reward_scale", &PpoParams::reward_scale);
  b.Member("ppo.obs_clip", &PpoParams::obs_clip);
  b.Member("ppo.normalize_value", &PpoParams::normalize_value);
  b.Member("ppo.total_steps", &PpoParams::total_steps);
  b.Member("ppo.checkpoint_every", &PpoParams::checkpoint_every);
  b.Member("ppo.threads", &PpoParams::threads);
  b.Member("ppo.torch_threads", &PpoParams::torch_threads);
  b.Member("ppo.seed", &PpoParams::seed);
  b.Member("ppo.overlap", &PpoParams::overlap);
  b.Member("ppo.warm_start_epochs", &PpoParams::warm_start_epochs);
  b.Member("ppo.warm_start_batch", &PpoParams::warm_start_batch);
  b.Member("ppo.bc_weight", &PpoParams::bc_weight);
  b.Member("ppo.bc_decay", &PpoParams::bc_decay);
  b.Bind("ppo.tactile_encoder", [](PpoParams&, const YAML::Node&) {
    // Parsed but never read before 2026-12.
    throw std::invalid_argument(
        "'ppo.tactile_encoder' was removed: the encoder is "
        "'tactile.encoder' (a built-in name or a .pt file)");
  });
  return b;
}

}  // namespace

static TrainConfig ParseTrainConfigImpl(
    const std::string& text, const std::vector<std::string>& overrides,
    const std::string& source) {
  TrainConfig config;
  config.source_text = text;
  static const Bindings bindings = MakePpoBindings();
  const YAML::Node root = common::LoadYaml(text, source);
  std::vector<std::string> env_overrides;
  for (const std::string& o : overrides)
    if (o.rfind("ppo.", 0) != 0) env_overrides.push_back(o);
  if (root.IsMap() && root["ppo"])
    bindings.ApplyMap(config.ppo, root["ppo"], "ppo.", source);
  // The env parser reads everything but the ppo section.
  config.env = sim::ParseEnvConfig(text, env_overrides, source);
  for (const std::string& o : overrides)
    if (o.rfind("ppo.", 0) == 0) bindings.ApplyOverride(config.ppo, o);
  try {
    config.ppo.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
  return config;
}

TrainConfig ParseTrainConfig(const std::string& text,
                             const std::vector<std::string>& overrides,
                             const std::string& source) {
  try {
    return ParseTrainConfigImpl(text, overrides, source);
  } catch (const YAML::Exception& e) {  // e.g. a key that is not a name
    throw std::invalid_argument(source + ": malformed YAML: " + e.msg);
  }
}

TrainConfig LoadTrainConfig(const std::string& path,
                            const std::vector<std::string>& overrides) {
  sim::RequireConfigFile(path);
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read config '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseTrainConfig(buffer.str(), overrides, path);
}

void PpoParams::Validate() const {
  auto require = [](bool ok, const std::string& key,
                    const std::string& expected) {
    if (!ok)
      throw std::invalid_argument("ppo." + key + " is out of range: expected " +
                                  expected);
  };
  auto finite = [&](double v, const std::string& key, const std::string& r) {
    require(std::isfinite(v), key, r);
  };
  for (auto [v, key] : {std::pair{init_log_std, "init_log_std"},
                        {learning_rate, "learning_rate"},
                        {kl_threshold, "kl_threshold"},
                        {gamma, "gamma"},
                        {lambda, "lambda"},
                        {clip, "clip"},
                        {critic_coef, "critic_coef"},
                        {entropy_coef, "entropy_coef"},
                        {bounds_coef, "bounds_coef"},
                        {grad_norm, "grad_norm"},
                        {reward_scale, "reward_scale"},
                        {obs_clip, "obs_clip"},
                        {bc_weight, "bc_weight"},
                        {bc_decay, "bc_decay"}})
    finite(v, key, "a finite number");
  require(init_log_std >= -10 && init_log_std <= 2, "init_log_std", "[-10, 2]");
  require(entropy_coef >= 0 && entropy_coef <= 1, "entropy_coef", "[0, 1]");
  require(bounds_coef >= 0, "bounds_coef", ">= 0");
  require(!actor_hidden.empty(), "actor_hidden", "at least one layer");
  require(!critic_hidden.empty(), "critic_hidden", "at least one layer");
  // Bounds a 2-core, 24 GB machine can hold (a 200000-unit layer would
  // allocate for minutes and ignore SIGTERM meanwhile).
  require(actor_hidden.size() <= 16, "actor_hidden", "at most 16 layers");
  require(critic_hidden.size() <= 16, "critic_hidden", "at most 16 layers");
  for (int h : actor_hidden)
    require(h > 0 && h <= 8192, "actor_hidden", "sizes in [1, 8192]");
  for (int h : critic_hidden)
    require(h > 0 && h <= 8192, "critic_hidden", "sizes in [1, 8192]");
  require(num_envs >= 1 && num_envs <= 65536, "num_envs", "[1, 65536]");
  require(horizon >= 1, "horizon", ">= 1");
  require(mini_epochs >= 1, "mini_epochs", ">= 1");
  require(minibatch_size >= 1 && minibatch_size <= num_envs * horizon,
          "minibatch_size", "[1, num_envs × horizon]");
  require(learning_rate > 0 && learning_rate < 1, "learning_rate", "(0, 1)");
  require(kl_threshold > 0, "kl_threshold", "> 0");
  require(gamma > 0 && gamma <= 1, "gamma", "(0, 1]");
  require(lambda >= 0 && lambda <= 1, "lambda", "[0, 1]");
  require(clip > 0 && clip < 1, "clip", "(0, 1)");
  require(critic_coef >= 0, "critic_coef", ">= 0");
  require(grad_norm > 0, "grad_norm", "> 0");
  require(reward_scale > 0, "reward_scale", "> 0");
  require(obs_clip > 0, "obs_clip", "> 0");
  require(total_steps >= 1, "total_steps", ">= 1");
  require(checkpoint_every >= 1, "checkpoint_every", ">= 1");
  require(threads >= 1 && threads <= 256, "threads", "[1, 256]");
  require(torch_threads >= 1 && torch_threads <= 256, "torch_threads",
          "[1, 256]");
  require(warm_start_epochs >= 0, "warm_start_epochs", ">= 0");
  require(warm_start_batch >= 1, "warm_start_batch", ">= 1");
  require(bc_weight >= 0, "bc_weight", ">= 0");
  require(bc_decay > 0 && bc_decay <= 1, "bc_decay", "(0, 1]");
}

}  // namespace t2m::rl
