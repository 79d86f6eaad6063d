// `tac2motion policy info FILE` prints what a policy file holds (network,
// progress, normalizers, the training config it carries, its interface);
// `policy convert FILE --config C` embeds the config of an older policy
// file, so that it runs without --config from then on; `policy export FILE
// --out M.pt` writes it as TorchScript for Python (rl/torchscript_export.h).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "apps/commands.h"
#include "apps/onnx_export.h"
#include "apps/run_folder.h"
#include "common/atomic_file.h"
#include "common/input_file.h"
#include "rl/policy_file.h"
#include "rl/torchscript_export.h"
#include "sim/scene/scene_params.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_variants.h"
#include "sim/task/policy_interface.h"

namespace t2m::apps {
namespace {

std::string Sizes(const std::vector<int>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i)
    s += (i ? "," : "") + std::to_string(v[i]);
  return s + "]";
}

void RunInfo(const std::string& path) {
  const rl::PolicyFileInfo info = rl::ReadPolicyFile(path);
  std::printf("%s\n", path.c_str());
  std::printf("  network     actor %d -> %s -> %d, critic %d -> %s -> 1\n",
              info.obs_dim, Sizes(info.actor_hidden).c_str(), info.action_dim,
              info.state_dim, Sizes(info.critic_hidden).c_str());
  std::printf("  trained     %ld iterations, %ld env steps\n", info.iteration,
              info.env_steps);
  std::printf("  normalizers %.0f samples, observation clip ±%g\n",
              info.normalizer_samples, info.obs_clip);
  if (!info.self_describing()) {
    std::printf(
        "  config      none (written before policies described themselves): "
        "run it with --config, or `tac2motion policy convert %s --config "
        "<its config.yaml>`\n",
        path.c_str());
    return;
  }
  const rl::PolicyMetadata& m = info.metadata;
  std::printf("  written by  tac2motion %s\n", m.toolkit_version.c_str());
  const sim::EnvParams env =
      sim::ParseEnvConfig(m.env_config, {}, path + " (its training config)");
  // A policy for several lids drew one of `lids` per episode: its config's
  // lid is only the scene it was built from.
  const auto lids = sim::LidVariants(env);
  const std::string reward = sim::RewardVariantName(env.reward.variant);
  if (lids.size() > 1) {
    std::printf("  task        one lid per episode (below), reward %s\n",
                reward.c_str());
    std::printf("  lids        %zu, one per episode:", lids.size());
    for (size_t i = 0; i < lids.size(); ++i)
      std::printf("%s %s", i ? "," : "", lids[i].Name().c_str());
    std::printf("\n");
  } else {
    std::printf("  task        %s lid, radius %.0f mm, reward %s\n",
                sim::LidShapeName(env.scene.lid.shape).c_str(),
                1e3 * env.scene.lid.radius, reward.c_str());
  }
  std::printf("  task ver.   v%d%s\n", env.task_version,
              env.task_version == 1
                  ? " (60 Hz, the light lid: every policy before 2026-12-19)"
                  : " (the paper's task: sim/task/task_version.cc)");
  std::printf("  rate        %.4g Hz (deploy runs at it)\n", env.PolicyRate());
  const bool coupled = env.scene.hand.actuation == sim::HandActuation::kCoupled;
  std::printf("  actuation   %s (deploy --hand %s)\n",
              sim::HandActuationName(env.scene.hand.actuation),
              coupled ? "real" : "sim");
  std::printf("  tactile     %s%s\n", env.tactile.encoder.c_str(),
              m.encoder_bytes.empty()
                  ? " (built in)"
                  : (" (embedded, " + std::to_string(m.encoder_bytes.size()) +
                     " bytes)")
                        .c_str());
  std::printf("  interface  ");
  for (const auto& [key, value] : sim::PolicyInterface(env))
    std::printf(" %s=%s", key.c_str(), value.c_str());
  std::printf("\n  config (%zu bytes, as trained):\n", m.env_config.size());
  std::istringstream lines(m.env_config);
  for (std::string line; std::getline(lines, line);)
    std::printf("    %s\n", line.c_str());
}

// The first task setting two configs disagree on ("" if none): the task
// version, reward variant, lid, hand and the policy interface.
std::string TaskDifference(const sim::EnvParams& a, const sim::EnvParams& b) {
  auto differ = [](const std::string& key, const std::string& x,
                   const std::string& y) {
    return x == y ? std::string() : key + ": " + x + " -> " + y;
  };
  auto lids = [](const sim::EnvParams& e) {
    std::string names;
    for (const auto& lid : sim::LidVariants(e)) names += lid.Name() + ";";
    return names;
  };
  for (const std::string& d :
       {differ("task.version", std::to_string(a.task_version),
               std::to_string(b.task_version)),
        differ("reward.variant", sim::RewardVariantName(a.reward.variant),
               sim::RewardVariantName(b.reward.variant)),
        differ("lid", lids(a), lids(b)),
        differ("hand.actuation", sim::HandActuationName(a.scene.hand.actuation),
               sim::HandActuationName(b.scene.hand.actuation)),
        sim::FirstInterfaceDifference(a, b)})
    if (!d.empty()) return d;
  return "";
}

void RunConvert(const std::string& in, const std::string& config,
                const std::vector<std::string>& overrides, std::string out,
                bool relabel) {
  const std::string text = common::ReadInputFile(config, "config");
  const sim::EnvParams now = sim::ParseEnvConfig(text, overrides, config);
  if (out.empty()) out = in;
  // In place is the default; any other file of the policy's run is not.
  std::vector<NamedPath> inputs = {{"--config", config}};
  for (const NamedPath& file :
       RunOwnFiles(std::filesystem::path(in).parent_path().string()))
    if (!SameFile(file.path, in)) inputs.push_back(file);
  CheckOutputs({{"--out", out}}, inputs);
  // A checkpoint converted in place would lose the optimizer state that
  // the next --resume needs (policy files are written without it).
  const rl::PolicyFileInfo info = rl::ReadPolicyFile(in);
  std::error_code ec;
  if (std::filesystem::equivalent(in, out, ec) && info.has_optimizer)
    throw std::runtime_error(
        "'" + in +
        "' is a training checkpoint: converting it in place would strip the "
        "optimizer state --resume needs; give --out <policy.pt>");
  // Embedding another task's config would make the policy lie about what it
  // was trained on.
  const rl::PolicyMetadata& old = info.metadata;
  if (!old.empty() && !relabel) {
    const std::string diff = TaskDifference(
        sim::ParseEnvConfig(old.env_config, {}, in + " (its embedded config)"),
        now);
    if (!diff.empty())
      throw std::runtime_error("'" + in + "' was trained on another task (" +
                               diff + "); give --relabel to embed " + config +
                               " anyway");
  }
  rl::EmbedPolicyConfig(in, ConfigWithOverrides(text, overrides), out);
  std::printf("wrote %s: %s's config embedded; it runs without --config\n",
              out.c_str(), config.c_str());
}

}  // namespace

void RegisterPolicyCommands(CLI::App& app) {
  CLI::App* policy =
      app.add_subcommand("policy", "inspect, convert or export a policy file");
  policy->require_subcommand(1);
  auto info_path = std::make_shared<std::string>();
  CLI::App* info = policy->add_subcommand("info", "what a policy file holds");
  info->add_option("file", *info_path, "policy.pt or checkpoint.pt")
      ->required();  // checked as a regular file when read (a FIFO blocks)
  info->callback([info_path] { RunInfo(*info_path); });
  struct ConvertOptions {
    std::string in, config, out;
    std::vector<std::string> overrides;
    bool relabel = false;
  };
  auto c = std::make_shared<ConvertOptions>();
  CLI::App* convert = policy->add_subcommand(
      "convert", "embed the training config in an older policy file");
  convert->add_option("file", c->in, "policy.pt")->required();
  convert->add_option("--config", c->config, "the config it was trained with")
      ->required();
  convert->add_option("--set", c->overrides,
                      "an override it was trained with, key=value");
  convert->add_option("--out", c->out, "output (default: in place)");
  convert->add_flag("--relabel", c->relabel,
                    "embed the config even if the file already carries one "
                    "for another task (variant, lid, hand, interface)");
  convert->callback(
      [c] { RunConvert(c->in, c->config, c->overrides, c->out, c->relabel); });
  auto r = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* reseal = policy->add_subcommand(
      "reseal",
      "seal an older policy file: a digest over its embedded config, so "
      "that an edit to it reads as corrupt");
  reseal->add_option("file", r->first, "policy.pt")->required();
  reseal->add_option("--out", r->second, "output (default: in place)");
  reseal->callback([r] {
    const std::string out = r->second.empty() ? r->first : r->second;
    std::vector<NamedPath> inputs;
    for (const NamedPath& file :
         RunOwnFiles(std::filesystem::path(r->first).parent_path().string()))
      if (!SameFile(file.path, r->first)) inputs.push_back(file);
    CheckOutputs({{"--out", out}}, inputs);
    rl::ResealPolicyFile(r->first, out);
    std::printf(
        "wrote %s: sealed (its config, interface and progress under "
        "a digest)\n",
        out.c_str());
  });
  auto e = std::make_shared<std::pair<std::string, std::string>>();
  CLI::App* exporter = policy->add_subcommand(
      "export",
      "write a TorchScript module (torch.jit.load) or, for --out X.onnx, an "
      "ONNX graph (ONNX Runtime, OpenCV DNN)");
  exporter->add_option("file", e->first, "policy.pt or checkpoint.pt")
      ->required();
  exporter->add_option("--out", e->second, "the TorchScript file to write")
      ->required();
  exporter->callback([e] {
    std::vector<NamedPath> inputs = {{"the policy", e->first}};
    for (const NamedPath& file :
         RunOwnFiles(std::filesystem::path(e->first).parent_path().string()))
      inputs.push_back(file);
    CheckOutputs({{"--out", e->second}}, inputs);
    if (IsOnnxPath(e->second)) return ExportOnnx(e->first, e->second);
    const rl::ExportSummary s = rl::ExportTorchScript(e->first, e->second);
    std::printf(
        "wrote %s: TorchScript, forward(obs[..., %d]) -> actions[..., %d] "
        "(normalizer, clip, %d-layer actor mean)\n",
        e->second.c_str(), s.obs_dim, s.action_dim, s.layers);
  });
}

}  // namespace t2m::apps
