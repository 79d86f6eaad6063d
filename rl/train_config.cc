#include "rl/train_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "sim/task/env_config.h"

namespace t2m::rl {
namespace {

using Setter = std::function<void(PpoParams&, const YAML::Node&)>;

// .nan and .inf parse as doubles: refuse them where they are read.
template <typename T>
void RequireFinite(const char* key, const YAML::Node& n, const T& value) {
  if constexpr (std::is_floating_point_v<T>)
    if (!std::isfinite(value))
      throw std::invalid_argument(std::string("ppo.") + key + " = " +
                                  n.Scalar() + " is not a finite number");
}

std::map<std::string, Setter> PpoBindings() {
  std::map<std::string, Setter> b;
#define T2M_BIND(key, type)                         \
  b[#key] = [](PpoParams& p, const YAML::Node& n) { \
    p.key = n.as<type>();                           \
    RequireFinite(#key, n, p.key);                  \
  }
  T2M_BIND(actor_hidden, std::vector<int>);
  T2M_BIND(critic_hidden, std::vector<int>);
  T2M_BIND(init_log_std, double);
  T2M_BIND(num_envs, int);
  T2M_BIND(horizon, int);
  T2M_BIND(mini_epochs, int);
  T2M_BIND(minibatch_size, int);
  T2M_BIND(learning_rate, double);
  T2M_BIND(adaptive_lr, bool);
  T2M_BIND(kl_threshold, double);
  T2M_BIND(gamma, double);
  T2M_BIND(lambda, double);
  T2M_BIND(clip, double);
  T2M_BIND(critic_coef, double);
  T2M_BIND(entropy_coef, double);
  T2M_BIND(bounds_coef, double);
  T2M_BIND(grad_norm, double);
  T2M_BIND(reward_scale, double);
  T2M_BIND(obs_clip, double);
  T2M_BIND(normalize_value, bool);
  T2M_BIND(total_steps, long);
  T2M_BIND(checkpoint_every, int);
  T2M_BIND(threads, int);
  T2M_BIND(torch_threads, int);
  T2M_BIND(seed, unsigned long);
  T2M_BIND(warm_start_epochs, int);
  T2M_BIND(warm_start_batch, int);
  T2M_BIND(bc_weight, double);
  T2M_BIND(bc_decay, double);
#undef T2M_BIND
  return b;
}

void ApplyPpo(PpoParams& p, const std::string& key, const YAML::Node& value,
              const std::string& source) {
  static const auto bindings = PpoBindings();
  const auto it = bindings.find(key);
  if (key == "tactile_encoder")  // parsed but never read before 2026-12
    throw std::invalid_argument(
        source +
        ": 'ppo.tactile_encoder' was removed: the encoder is "
        "'tactile.encoder' (a built-in name or a .pt file)");
  if (it == bindings.end())
    throw std::invalid_argument(source + ": unknown key 'ppo." + key + "'");
  try {
    it->second(p, value);
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(source + ": bad value for 'ppo." + key + "'");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
}

}  // namespace

static TrainConfig ParseTrainConfigImpl(
    const std::string& text, const std::vector<std::string>& overrides,
    const std::string& source) {
  TrainConfig config;
  config.source_text = text;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": YAML syntax error: " + e.msg);
  }
  std::vector<std::string> env_overrides;
  for (const std::string& o : overrides)
    if (o.rfind("ppo.", 0) != 0) env_overrides.push_back(o);
  if (root.IsMap() && root["ppo"]) {
    const YAML::Node ppo = root["ppo"];
    if (!ppo.IsMap())
      throw std::invalid_argument(source + ": 'ppo' must be a mapping");
    std::set<std::string> seen;
    for (const auto& item : ppo) {
      if (!item.first.IsScalar())
        throw std::invalid_argument(source +
                                    ": a key under 'ppo' is not a name");
      const std::string key = item.first.as<std::string>();
      if (!seen.insert(key).second)
        throw std::invalid_argument(source + ": duplicate key 'ppo." + key +
                                    "'");
      ApplyPpo(config.ppo, key, item.second, source);
    }
  }
  // The env parser reads everything but the ppo section.
  config.env = sim::ParseEnvConfig(text, env_overrides, source);
  for (const std::string& o : overrides) {
    if (o.rfind("ppo.", 0) != 0) continue;
    const auto eq = o.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("--set '" + o + "': expected key=value");
    ApplyPpo(config.ppo, o.substr(4, eq - 4), YAML::Load(o.substr(eq + 1)),
             "--set");
  }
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
