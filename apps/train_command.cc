// `tac2motion train`: PPO on the lid task with a progress line, a metrics
// CSV, atomic checkpoints, --resume and a clean Ctrl-C.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "apps/commands.h"
#include "apps/run_folder.h"
#include "apps/stop_signal.h"
#include "common/atomic_file.h"
#include "rl/ppo_trainer.h"
#include "rl/tactile_encoder_factory.h"
#include "rl/train_config.h"

namespace t2m::apps {
namespace {

struct TrainOptions {
  std::string config;
  std::string out;
  std::vector<std::string> overrides;
  bool resume = false;
  bool force = false;      // replace an existing run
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
    long row_iteration = 0;
    try {
      row_iteration = std::stol(line.substr(0, line.find(',')));
    } catch (const std::exception&) {
      throw std::runtime_error(path + ": damaged row '" + line.substr(0, 40) +
                               "' (not an iteration number)");
    }
    if (row_iteration <= iteration) rows += line + "\n";
  }
  return rows;
}

// `elapsed` s since this session started at `start_steps` (a resumed run's
// ETA is from its own rate, not from steps done before).
void PrintProgress(const rl::IterationStats& s, long start_steps, long total,
                   double elapsed) {
  double rs = 0;
  for (const auto& [name, value] : s.env_metrics)
    if (name == "rs") rs = value;
  const double fraction = std::min(1.0, double(s.env_steps) / total);
  const int width = 24, filled = static_cast<int>(fraction * width);
  const double done = double(s.env_steps - start_steps);
  const double eta =
      done > 0 ? elapsed * std::max(0.0, double(total - s.env_steps)) / done
               : 0;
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

// About 2.4 MB of MuJoCo and buffers per env (1000 envs use 2.4 GB).
constexpr double kBytesPerEnv = 2.6e6;

double AvailableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("MemAvailable:", 0) == 0)
      return std::stod(line.substr(13)) * 1024;  // "MemAvailable:  N kB"
  return 0;                                      // unknown: no bound
}

int RunTrain(const TrainOptions& o) {
  // Parse first: a bad config must not touch the run folder.
  const rl::TrainConfig config = rl::LoadTrainConfig(o.config, o.overrides);
  const double memory = AvailableMemoryBytes();
  if (memory > 0 && config.ppo.num_envs * kBytesPerEnv > 0.8 * memory)
    throw std::runtime_error(
        "ppo.num_envs = " + std::to_string(config.ppo.num_envs) +
        " needs about " +
        std::to_string(int(config.ppo.num_envs * kBytesPerEnv / 1e9)) +
        " GB, more than this machine has free (" +
        std::to_string(int(memory / 1e9)) + " GB)");
  const RunFolder run(o.out, o.resume, o.force);
  const std::string checkpoint = run.File("checkpoint.pt"),
                    policy = run.File("policy.pt"),
                    metrics = run.File("metrics.csv"),
                    saved_config = run.File("config.yaml");
  const std::string effective =
      ConfigWithOverrides(config.source_text, o.overrides);
  if (o.resume && std::filesystem::exists(saved_config)) {
    std::ifstream in(saved_config);
    std::stringstream saved;
    saved << in.rdbuf();
    const std::string diff = FirstExperimentDifference(saved.str(), effective);
    if (!diff.empty())
      throw std::runtime_error("--resume with a different experiment (" + diff +
                               ") than " + saved_config +
                               "; only the budget may change");
  }
  common::WriteFileAtomically(saved_config, effective);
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
    // Rollouts restart at checkpoint_every boundaries; a checkpoint written
    // between them (Ctrl-C) resumes validly but not bit-identically.
    if (trainer.iteration() % config.ppo.checkpoint_every != 0)
      std::printf(
          "note: this checkpoint was written between checkpoint_every "
          "boundaries (an interrupted run): the continuation is valid but "
          "not bit-identical to an uninterrupted run\n");
  }
  const std::atomic<bool>& interrupted = StopOnSignal();
  const long total = config.ppo.total_steps;
  const long start_steps = trainer.env_steps();
  const auto start = std::chrono::steady_clock::now();
  auto save = [&] {
    trainer.SaveCheckpoint(checkpoint, true);
    trainer.SaveCheckpoint(policy, false);
  };
  while (trainer.env_steps() < total && !interrupted) {
    const rl::IterationStats stats = trainer.Iterate();
    if (header.empty()) header = CsvHeader(stats);
    rows += CsvRow(stats);
    common::WriteFileAtomically(metrics, header + rows);
    PrintProgress(
        stats, start_steps, total,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count());
    if (stats.iteration % config.ppo.checkpoint_every == 0) save();
  }
  save();
  std::printf("\n%s: %ld iterations, %ld steps; wrote %s, %s, %s\n",
              interrupted ? "interrupted" : "done", trainer.iteration(),
              trainer.env_steps(), checkpoint.c_str(), policy.c_str(),
              metrics.c_str());
  // A stopped run is not a finished one: 128 + the signal, as a shell does.
  return interrupted ? 128 + StopSignalNumber() : 0;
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
  train->add_flag("--force", o->force,
                  "replace the run already in --out (checkpoint, policy and "
                  "metrics are lost)");
  train->callback([o] {
    const int rc = RunTrain(*o);
    if (rc != 0) std::exit(rc);  // after every output is written and closed
  });
}

}  // namespace t2m::apps
