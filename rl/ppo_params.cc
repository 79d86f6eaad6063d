#include "rl/ppo_params.h"

#include <stdexcept>

namespace t2m::rl {
namespace {

using common::Range;
using Fields = common::ConfigFields<PpoParams>;

// A list of hidden-layer sizes ("[256, 256, 128]").
void AddLayers(Fields& f, const std::string& key,
               std::vector<int> PpoParams::*member, const std::string& help) {
  f.Custom(
      key, "list of integers",
      [member, key](PpoParams& p, const YAML::Node& n) {
        p.*member = common::ReadValue<std::vector<int>>(n, key);
      },
      [member](const PpoParams& p) {
        std::string out;
        for (int h : p.*member)
          out += (out.empty() ? "[" : ", ") + std::to_string(h);
        return out + "]";
      },
      "1-16 layers, sizes in [1, 8192]", help);
}

Fields MakePpoFields() {
  Fields f;
  auto num = [&f](const std::string& key, auto member, Range range,
                  const std::string& unit, const std::string& help) {
    f.Number(
        "ppo." + key,
        [member](PpoParams& p) -> decltype(auto) { return (p.*member); }, range,
        unit, help);
  };
  auto flag = [&f](const std::string& key, bool PpoParams::*member,
                   const std::string& help) {
    f.Flag(
        "ppo." + key, [member](PpoParams& p) -> bool& { return p.*member; },
        help);
  };
  AddLayers(f, "ppo.actor_hidden", &PpoParams::actor_hidden,
            "actor MLP (ELU) hidden sizes");
  AddLayers(f, "ppo.critic_hidden", &PpoParams::critic_hidden,
            "critic MLP hidden sizes");
  num("init_log_std", &PpoParams::init_log_std, Range::Closed(-10, 2), "",
      "initial log std of the Gaussian policy");
  num("num_envs", &PpoParams::num_envs, Range::Closed(1, 65536), "",
      "parallel envs");
  num("horizon", &PpoParams::horizon, Range::AtLeast(1), "policy steps",
      "rollout length per env per iteration");
  num("mini_epochs", &PpoParams::mini_epochs, Range::AtLeast(1), "",
      "passes over each rollout");
  num("minibatch_size", &PpoParams::minibatch_size, Range::AtLeast(1),
      "samples", "per gradient step (<= num_envs × horizon)");
  num("learning_rate", &PpoParams::learning_rate, Range::Open(0, 1), "",
      "Adam step size (initial, with adaptive_lr)");
  flag("adaptive_lr", &PpoParams::adaptive_lr, "adaptive-KL schedule");
  num("kl_threshold", &PpoParams::kl_threshold, Range::Above(0), "",
      "target KL of the adaptive schedule");
  num("gamma", &PpoParams::gamma, Range::OpenClosed(0, 1), "", "discount");
  num("lambda", &PpoParams::lambda, Range::Closed(0, 1), "", "GAE λ");
  num("clip", &PpoParams::clip, Range::Open(0, 1), "",
      "surrogate and value clip");
  num("critic_coef", &PpoParams::critic_coef, Range::AtLeast(0), "",
      "value-loss weight");
  num("entropy_coef", &PpoParams::entropy_coef, Range::Closed(0, 1), "",
      "entropy bonus");
  num("bounds_coef", &PpoParams::bounds_coef, Range::AtLeast(0), "",
      "penalty on |μ| beyond 1.1");
  num("grad_norm", &PpoParams::grad_norm, Range::Above(0), "",
      "gradient-norm clip");
  num("reward_scale", &PpoParams::reward_scale, Range::Above(0), "",
      "rewards are multiplied by this");
  num("obs_clip", &PpoParams::obs_clip, Range::Above(0), "",
      "clip of the normalized observations");
  flag("normalize_value", &PpoParams::normalize_value,
       "running normalization of the value targets");
  num("total_steps", &PpoParams::total_steps, Range::AtLeast(1), "policy steps",
      "budget, summed over envs");
  num("checkpoint_every", &PpoParams::checkpoint_every, Range::AtLeast(1),
      "iterations", "checkpoint period");
  num("threads", &PpoParams::threads, Range::Closed(1, 256), "",
      "env worker threads");
  num("torch_threads", &PpoParams::torch_threads, Range::Closed(1, 256), "",
      "libtorch intra-op threads");
  num("seed", &PpoParams::seed, Range::AtLeast(0), "", "training seed");
  flag("overlap", &PpoParams::overlap,
       "collect the next rollout while the learner updates");
  num("warm_start_epochs", &PpoParams::warm_start_epochs, Range::AtLeast(0), "",
      "behaviour-cloning passes over the demos (train --warm-start)");
  num("warm_start_batch", &PpoParams::warm_start_batch, Range::AtLeast(1),
      "samples", "per behaviour-cloning step");
  num("bc_weight", &PpoParams::bc_weight, Range::AtLeast(0), "",
      "BC term in the PPO loss (0 = off)");
  num("bc_decay", &PpoParams::bc_decay, Range::OpenClosed(0, 1), "",
      "its decay per iteration");
  // Parsed but never read before 2026-12: refused with where it went.
  f.Alias("ppo.tactile_encoder", [](PpoParams&, const YAML::Node&) {
    throw std::invalid_argument(
        "'ppo.tactile_encoder' was removed: the encoder is "
        "'tactile.encoder' (a built-in name or a .pt file)");
  });
  return f;
}

}  // namespace

const common::ConfigFields<PpoParams>& PpoFields() {
  static const Fields fields = MakePpoFields();
  return fields;
}

void PpoParams::Validate() const {
  PpoFields().Validate(*this);  // every key's declared range
  // Lists and what relates two keys.
  auto require = [](bool ok, const std::string& key,
                    const std::string& expected) {
    if (!ok)
      throw std::invalid_argument("ppo." + key + " is out of range: expected " +
                                  expected);
  };
  // Bounds a 2-core, 24 GB machine can hold (a 200000-unit layer would
  // allocate for minutes and ignore SIGTERM meanwhile).
  for (const auto& [layers, key] : {std::pair{&actor_hidden, "actor_hidden"},
                                    {&critic_hidden, "critic_hidden"}}) {
    require(!layers->empty(), key, "at least one layer");
    require(layers->size() <= 16, key, "at most 16 layers");
    for (int h : *layers)
      require(h > 0 && h <= 8192, key, "sizes in [1, 8192]");
  }
  require(static_cast<long>(minibatch_size) <=
              static_cast<long>(num_envs) * horizon,
          "minibatch_size", "[1, num_envs × horizon]");
}

}  // namespace t2m::rl
