// `tac2motion train`: PPO on the lid task with a progress line, a metrics
// CSV, atomic checkpoints, --resume and a clean Ctrl-C.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "apps/commands.h"
#include "rl/ppo_trainer.h"
#include "rl/tactile_autoencoder.h"
#include "rl/train_config.h"
#include "sim/atomic_file.h"

namespace t2m::apps {
namespace {

std::atomic<bool> interrupted{false};
void OnSignal(int) { interrupted = true; }

struct TrainOptions {
  std::string config;
  std::string out;
  std::vector<std::string> overrides;
  bool resume = false;
  std::string warm_start;  // demos folder or demos.csv
};

std::string CsvHeader(const rl::IterationStats& s) {
  std::string h =
      "iteration,env_steps,steps_per_s,mean_reward,episode_return,actor_loss,"
      "critic_loss,bounds_loss,entropy,kl,lr,t_physics,t_inference,t_update,"
      "bc_loss";
  for (const auto& [name, value] : s.env_metrics) h += "," + name;
  return h + "\n";
}

std::string CsvRow(const rl::IterationStats& s) {
  char buffer[512];
  std::snprintf(
      buffer, sizeof(buffer),
      "%ld,%ld,%.1f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.4f,%.4f,%.4f,"
      "%.6g",
      s.iteration, s.env_steps, s.steps_per_second, s.mean_reward,
      s.episode_return, s.actor_loss, s.critic_loss, s.bounds_loss, s.entropy,
      s.kl, s.learning_rate, s.seconds_physics, s.seconds_inference,
      s.seconds_update, s.bc_loss);
  std::string row = buffer;
  for (const auto& [name, value] : s.env_metrics) {
    std::snprintf(buffer, sizeof(buffer), ",%.6g", value);
    row += buffer;
  }
  return row + "\n";
}

// Rows of an existing metrics.csv up to `iteration` (for --resume).
std::string KeepRowsUpTo(const std::string& path, long iteration,
                         std::string* header) {
  std::ifstream in(path);
  std::string line, rows;
  bool first = true;
  while (std::getline(in, line)) {
    if (first) {
      *header = line + "\n";
      first = false;
      continue;
    }
    if (std::stol(line.substr(0, line.find(','))) <= iteration)
      rows += line + "\n";
  }
  return rows;
}

void PrintProgress(const rl::IterationStats& s, long total, double elapsed) {
  double rs = 0;
  for (const auto& [name, value] : s.env_metrics)
    if (name == "rs") rs = value;
  const double fraction = std::min(1.0, double(s.env_steps) / total);
  const int width = 24, filled = static_cast<int>(fraction * width);
  const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
  std::printf(
      "%s[%s%s] %3.0f%% it %ld | %.2fM/%.2fM steps | %.0f steps/s | ETA "
      "%02d:%02d | "
      "return %.1f | RS %.4f%s",
      isatty(1) ? "\r" : "", std::string(filled, '#').c_str(),
      std::string(width - filled, '.').c_str(), 100 * fraction, s.iteration,
      s.env_steps / 1e6, total / 1e6, s.steps_per_second, int(eta) / 60,
      int(eta) % 60, s.episode_return, rs, isatty(1) ? "" : "\n");
  std::fflush(stdout);
}

void RunTrain(const TrainOptions& o) {
  namespace fs = std::filesystem;
  fs::create_directories(o.out);
  const std::string checkpoint = o.out + "/checkpoint.pt",
                    policy = o.out + "/policy.pt",
                    metrics = o.out + "/metrics.csv";
  const rl::TrainConfig config = rl::LoadTrainConfig(o.config, o.overrides);
  sim::WriteFileAtomically(o.out + "/config.yaml", config.source_text);
  auto scene = std::make_shared<const sim::Scene>(config.env.scene);
  const auto encoder = rl::MakeTactileEncoder(config.env.tactile.encoder,
                                              scene->taxels_per_finger());
  rl::BatchedLidEnv env(std::make_unique<sim::BatchedEnv>(
      scene, config.env, config.ppo.num_envs, config.ppo.threads,
      config.ppo.seed, encoder));
  rl::PpoTrainer trainer(env, config.ppo);
  std::string header, rows;
  if (!o.warm_start.empty() && !o.resume) {
    const rl::DemoDataset demos = rl::LoadDemos(
        o.warm_start, env.obs_dim(), env.state_dim(), env.action_dim(),
        config.ppo.gamma, config.ppo.reward_scale);
    const rl::WarmStartStats w = trainer.WarmStart(demos);
    std::printf(
        "warm start from %s: %d samples in %d episodes, %d BC steps; actor "
        "MSE to the demo actions %.4f -> %.4f, critic MSE %.3f -> %.3f%s\n",
        o.warm_start.c_str(), w.samples, w.episodes, w.gradient_steps,
        w.actor_mse_before, w.actor_mse_after, w.critic_mse_before,
        w.critic_mse_after,
        config.ppo.bc_weight > 0 ? " (BC term kept in the PPO loss)" : "");
  }
  if (o.resume) {
    trainer.LoadCheckpoint(checkpoint);
    rows = KeepRowsUpTo(metrics, trainer.iteration(), &header);
    std::printf("resumed %s at iteration %ld (%ld steps)\n", checkpoint.c_str(),
                trainer.iteration(), trainer.env_steps());
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const long total = config.ppo.total_steps;
  const auto start = std::chrono::steady_clock::now();
  auto save = [&] {
    trainer.SaveCheckpoint(checkpoint, true);
    trainer.SaveCheckpoint(policy, false);
  };
  while (trainer.env_steps() < total && !interrupted) {
    const rl::IterationStats stats = trainer.Iterate();
    if (header.empty()) header = CsvHeader(stats);
    rows += CsvRow(stats);
    sim::WriteFileAtomically(metrics, header + rows);
    PrintProgress(
        stats, total,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count());
    if (stats.iteration % config.ppo.checkpoint_every == 0) save();
  }
  save();
  std::printf("\n%s: %ld iterations, %ld steps; wrote %s, %s, %s\n",
              interrupted ? "interrupted" : "done", trainer.iteration(),
              trainer.env_steps(), checkpoint.c_str(), policy.c_str(),
              metrics.c_str());
}

}  // namespace

void RegisterTrainCommands(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* train =
      app.add_subcommand("train", "train a PPO policy on the lid task");
  train->add_option("--config", o->config, "YAML config (env sections + ppo:)")
      ->required();
  train
      ->add_option("--out", o->out,
                   "run folder (checkpoint.pt, policy.pt, metrics.csv)")
      ->required();
  train->add_option("--set", o->overrides,
                    "override key=value, e.g. ppo.num_envs=128");
  train->add_flag("--resume", o->resume, "continue from <out>/checkpoint.pt");
  train->add_option("--warm-start", o->warm_start,
                    "behaviour-clone gait demos (a `tac2motion gait` folder) "
                    "before PPO; see ppo.warm_start_* and ppo.bc_*");
  train->callback([o] { RunTrain(*o); });
}

}  // namespace t2m::apps
