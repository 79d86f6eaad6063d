// `tac2motion train`: PPO on the lid task with a progress line, a metrics
// CSV, atomic checkpoints, --resume and a clean Ctrl-C.
#include <unistd.h>

#include <csignal>
#include <cstdlib>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "apps/commands.h"
#include "apps/rank_launcher.h"
#include "apps/run_folder.h"
#include "apps/stop_signal.h"
#include "apps/training_log.h"
#include "common/atomic_file.h"
#include "common/input_file.h"
#include "common/memory_check.h"
#include "common/request_limits.h"
#include "rl/blas_library.h"
#include "rl/distributed/launch_settings.h"
#include "rl/distributed/process_group.h"
#include "rl/policy_file.h"
#include "rl/ppo_trainer.h"
#include "rl/train_config.h"
#include "sim/task/env_assembly.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_variants.h"
#include "sim/task/policy_interface.h"

namespace t2m::apps {
namespace {

struct TrainOptions {
  std::string config;
  std::string out;
  std::vector<std::string> overrides;
  bool resume = false;
  bool force = false;          // replace an existing run
  std::string warm_start;      // demos folder or demos.csv
  std::string init_from;       // a policy whose weights start the run
  bool keep_policies = false;  // policies/policy_<steps>.pt at checkpoints
  int nproc = 1;               // ranks to start on this machine
};

int RunTrain(const TrainOptions& o, const rl::TrainConfig& config,
             rl::distributed::ProcessGroup* group);

// Joins the distributed run the environment describes (if any), trains,
// and tells the other ranks why when this rank fails.
int RunTrainAsRank(const TrainOptions& o) {
  // Parse first, once: a bad config must not touch the run folder or the
  // network.
  const rl::TrainConfig config = rl::LoadTrainConfig(o.config, o.overrides);
  const rl::distributed::LaunchSettings launch =
      rl::distributed::ReadLaunchSettings();
  if (!launch.distributed()) return RunTrain(o, config, nullptr);
  rl::distributed::ProcessGroup group(launch);
  // Every rank trains the same experiment: a rank started by hand with
  // another ppo.num_envs would otherwise abort inside Gloo's threads at the
  // first collective whose size differs. Each rank throws the same error.
  const std::vector<std::string> experiments = group.Exchange(
      "experiment", ConfigWithOverrides(config.source_text, o.overrides));
  for (int r = 1; r < group.world_size(); ++r) {
    std::string diff =
        FirstExperimentDifference(experiments[0], experiments[r]);
    const long steps_r =
        rl::ParseTrainConfig(experiments[r], {}, "rank config").ppo.total_steps;
    const long steps_0 =
        rl::ParseTrainConfig(experiments[0], {}, "rank config").ppo.total_steps;
    if (diff.empty() && steps_r != steps_0)
      diff = "ppo.total_steps: " + std::to_string(steps_0) + " -> " +
             std::to_string(steps_r);
    if (!diff.empty())
      throw std::runtime_error(
          launch.Describe() + ": rank " + std::to_string(r) +
          " trains another experiment than rank 0 (" + diff +
          "): start every rank with the same --config "
          "and --set");
  }
  if (group.rank() == 0)
    std::printf("distributed: %d ranks, rendezvous at %s:%d\n",
                group.world_size(), launch.master_addr.c_str(),
                launch.master_port);
  try {
    const int rc = RunTrain(o, config, &group);
    group.Barrier("final barrier");  // nobody leaves while others need it
    return rc;
  } catch (const std::exception& e) {
    group.ReportFailure(e.what());
    throw std::runtime_error(launch.Describe() + ": " + e.what());
  }
}

int RunTrain(const TrainOptions& o, const rl::TrainConfig& config,
             rl::distributed::ProcessGroup* group) {
  // Rank 0 alone owns the run folder and writes to the terminal.
  const bool lead = group == nullptr || group->rank() == 0;
  // An env per lid variant in every slot when the lid varies.
  common::RequireMemory(
      config.ppo.num_envs * common::kBytesPerEnv *
          sim::LidVariants(config.env).size(),
      "ppo.num_envs = " + std::to_string(config.ppo.num_envs));
  std::unique_ptr<RunFolder> run;
  if (lead) run = std::make_unique<RunFolder>(o.out, o.resume, o.force);
  auto file = [&](const char* name) { return lead ? run->File(name) : ""; };
  const std::string checkpoint = file("checkpoint.pt"),
                    policy = file("policy.pt"), metrics = file("metrics.csv"),
                    saved_config = file("config.yaml");
  const std::string effective =
      ConfigWithOverrides(config.source_text, o.overrides);
  // Every warm-start path exists, resumed or not (a typo is not ignored).
  std::stringstream warm_paths(o.warm_start);
  for (std::string p; std::getline(warm_paths, p, ',');)
    if (!p.empty() && !std::filesystem::exists(p))
      throw std::runtime_error("--warm-start '" + p +
                               "': no such file or folder");
  if (lead && o.resume) {
    // The experiment of the run: its config.yaml, or, if that was deleted,
    // the config embedded in its checkpoint.
    std::string saved, source = saved_config;
    if (std::filesystem::exists(saved_config)) {
      saved = common::ReadInputFile(saved_config, "the run's config");
    } else if (std::filesystem::exists(checkpoint)) {
      saved = rl::ReadPolicyFile(checkpoint).metadata.env_config;
      source = checkpoint + " (its embedded config; config.yaml is missing)";
    }
    if (saved.empty())
      throw std::runtime_error(
          "--resume: " + saved_config +
          " is missing and the checkpoint carries no config: cannot tell "
          "whether this is the same experiment");
    const std::string diff = FirstExperimentDifference(saved, effective);
    if (!diff.empty())
      throw std::runtime_error("--resume with a different experiment (" + diff +
                               ") than " + source +
                               "; only the budget may change");
  }
  const sim::EnvAssembly assembly(config.env);
  // Each rank's envs draw their own randomization (seed offset by rank).
  const unsigned long env_seed =
      config.ppo.seed + (group ? 1000003ul * group->rank() : 0ul);
  rl::BatchedLidEnv env(
      assembly.MakeBatch(config.ppo.num_envs, config.ppo.threads, env_seed));
  // The networks too: weights, gradients and Adam's two moments (4 floats
  // per parameter), plus a minibatch of activations forward and backward.
  auto network_bytes = [&](const std::vector<int>& hidden, int in, int out) {
    double params = 0, activations = 0;
    int width = in;
    for (int h : hidden) {
      params += double(width) * h + h;
      activations += h;
      width = h;
    }
    params += double(width) * out + out;
    return 16 * params + 8 * activations * config.ppo.minibatch_size;
  };
  common::RequireMemory(
      network_bytes(config.ppo.actor_hidden, env.obs_dim(), env.action_dim()) +
          network_bytes(config.ppo.critic_hidden, env.state_dim(), 1),
      "the networks (ppo.actor_hidden, ppo.critic_hidden)");
  rl::PpoTrainer trainer(env, config.ppo, group);
  // The policy files describe themselves: no --config to run them.
  trainer.set_policy_metadata(rl::MakePolicyMetadata(effective));
  const std::string blas = rl::BlasLibrary();
  if (lead) {
    std::printf("matrix products on %s\n", blas.empty() ? "?" : blas.c_str());
    if (rl::BlasIsAtlas(blas))
      std::printf(
          "warning: libtorch runs on ATLAS, 2x slower than OpenBLAS here: "
          "run scripts/install-deps.sh (it selects OpenBLAS's libblas.so.3)\n");
  }
  std::string header, rows;
  double wall_before = 0;  // training wall-clock of earlier sessions
  if (!o.init_from.empty() && !o.resume) {
    if (lead) {
      // The policy must act and observe as this run's env does.
      const rl::PolicyFileInfo init = rl::ReadPolicyFile(o.init_from);
      if (!init.metadata.env_config.empty()) {
        const std::string d = sim::FirstInterfaceDifference(
            sim::ParseEnvConfig(init.metadata.env_config, {}, o.init_from),
            config.env);
        if (!d.empty())
          throw std::invalid_argument("--init-from " + o.init_from +
                                      ": its interface differs (" + d + ")");
      }
      trainer.InitializeFrom(o.init_from);
      std::printf("initialized from %s (weights and normalizers)\n",
                  o.init_from.c_str());
    }
    trainer.SyncFromRankZero();
  }
  if (!o.warm_start.empty() && !o.resume) {
    // Every rank keeps the demos for the BC term; rank 0's clone is kept.
    const rl::DemoDataset demos = rl::LoadDemos(
        o.warm_start, env.obs_dim(), env.state_dim(), env.action_dim(),
        config.ppo.gamma, config.ppo.reward_scale);
    const rl::WarmStartStats w = trainer.WarmStart(demos);
    trainer.SyncFromRankZero();
    if (lead)
      std::printf(
          "warm start from %s: %d samples in %d episodes, %d BC steps; actor "
          "MSE to the demo actions %.4f -> %.4f, critic MSE %.3f -> "
          "%.3f%s\n",
          o.warm_start.c_str(), w.samples, w.episodes, w.gradient_steps,
          w.actor_mse_before, w.actor_mse_after, w.critic_mse_before,
          w.critic_mse_after,
          config.ppo.bc_weight > 0 ? " (BC term kept in the PPO loss)" : "");
  }
  if (o.resume) {
    if (lead) trainer.LoadCheckpoint(checkpoint);
    trainer.SyncFromRankZero();  // every rank continues from rank 0's file
    if (!o.warm_start.empty())
      trainer.KeepDemosForBc(rl::LoadDemos(
          o.warm_start, env.obs_dim(), env.state_dim(), env.action_dim(),
          config.ppo.gamma, config.ppo.reward_scale));
    if (lead) {
      const KeptRows kept = KeepRowsUpTo(metrics, trainer.iteration());
      rows = kept.rows;
      wall_before = kept.last_wall_s;
      std::printf("resumed %s at iteration %ld (%ld steps)\n",
                  checkpoint.c_str(), trainer.iteration(), trainer.env_steps());
      // Rollouts restart at checkpoint_every boundaries; a checkpoint
      // written between them (Ctrl-C) resumes validly but not
      // bit-identically.
      if (trainer.iteration() % config.ppo.checkpoint_every != 0)
        std::printf(
            "note: this checkpoint was written between checkpoint_every "
            "boundaries (an interrupted run): the continuation is valid but "
            "not bit-identical to an uninterrupted run\n");
    }
  }
  // Only now, with every input read and the checkpoint loaded: a failing
  // --resume leaves the run's config.yaml as it was.
  if (lead) {
    common::WriteFileAtomically(saved_config, effective);
    RecordMachine(file("machine.txt"), trainer.env_steps());
  }
  const std::atomic<bool>& interrupted = StopOnSignal();
  const long total = config.ppo.total_steps;
  const long start_steps = trainer.env_steps();
  const auto start = std::chrono::steady_clock::now();
  SuccessWindow success;
  auto save = [&] {
    if (!lead) return;
    trainer.SaveCheckpoint(checkpoint, true);
    trainer.SaveCheckpoint(policy, false);
  };
  // Every rank stops at the same iteration (a signal may reach one first).
  bool stop = group ? group->AnyRank(interrupted) : interrupted.load();
  while (trainer.env_steps() < total && !stop) {
    const rl::IterationStats stats = trainer.Iterate();
    stop = group ? group->AnyRank(interrupted) : interrupted.load();
    if (!lead) continue;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    // This session's header: a superset of an older run's (new columns
    // come last), so its shorter rows still read by name.
    if (header.empty()) header = CsvHeader(stats);
    rows += CsvRow(stats, wall_before + elapsed, config.env.PolicyDt());
    common::WriteFileAtomically(metrics, header + rows);
    success.Add(stats);
    PrintProgress(stats, success.Rate(), start_steps, total, elapsed,
                  config.env.PolicyDt());
    if (stats.iteration % config.ppo.checkpoint_every == 0) {
      save();
      if (o.keep_policies) {
        // For learning curves measured by evaluation (time to solve).
        std::filesystem::create_directories(run->File("policies"));
        trainer.SaveCheckpoint(
            run->File("policies/policy_" + std::to_string(stats.env_steps) +
                      ".pt"),
            false);
      }
    }
  }
  save();
  if (lead)
    std::printf("\n%s: %ld iterations, %ld steps; wrote %s, %s, %s\n",
                stop ? "interrupted" : "done", trainer.iteration(),
                trainer.env_steps(), checkpoint.c_str(), policy.c_str(),
                metrics.c_str());
  // A stopped run is not a finished one: 128 + the signal, as a shell does.
  if (!stop) return 0;
  return 128 + (StopSignalNumber() != 0 ? StopSignalNumber() : SIGINT);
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
  train
      ->add_option("--init-from", o->init_from,
                   "start from a trained policy's weights and normalizers "
                   "(a curriculum: e.g. a cylinder policy on the square); "
                   "the optimizer and the budget start fresh")
      ->check(CLI::ExistingFile);
  train->add_option("--warm-start", o->warm_start,
                    "behaviour-clone gait demos (a `tac2motion gait` folder, "
                    "or several separated by commas) before PPO; see "
                    "ppo.warm_start_* and ppo.bc_*");
  train->add_flag("--keep-policies", o->keep_policies,
                  "also keep the policy of every checkpoint as "
                  "<out>/policies/policy_<steps>.pt");
  train->add_flag("--force", o->force,
                  "replace the run already in --out (checkpoint, policy and "
                  "metrics are lost)");
  train
      ->add_option(
          "--nproc", o->nproc,
          "start this many ranks on this machine (distributed PPO "
          "over c10d Gloo; several machines: docs/results/distributed.md)")
      ->check(CLI::Range(1, common::kMaxThreads));
  train->callback([o] {
    int rc = 0;
    if (o->nproc > 1) {
      if (std::getenv("WORLD_SIZE") != nullptr)
        throw std::runtime_error(
            "--nproc with WORLD_SIZE already set: a launcher started this "
            "process as one rank already; drop --nproc");
      rl::LoadTrainConfig(o->config, o->overrides);  // one error, not N
      rc = LaunchRanks(o->nproc, CommandLineWithoutNproc(),
                       rl::distributed::ReadLaunchSettings().timeout_s);
    } else {
      rc = RunTrainAsRank(*o);
    }
    if (rc != 0) std::exit(rc);  // after every output is written and closed
  });
}

}  // namespace t2m::apps
