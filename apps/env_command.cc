// `tac2motion env rollout`: run any controller (a policy, the scripted
// squeeze-and-rotate, the gait, zero or random actions; the same choice as
// `eval`) in the batched env and print what happened.
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/controller_choice.h"
#include "common/request_limits.h"
#include "sim/control/controller.h"
#include "sim/task/env_assembly.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_env.h"

namespace t2m::apps {
namespace {

struct RolloutOptions {
  std::string config;
  std::vector<std::string> overrides;
  ControllerChoice choice;
  int envs = 8;
  int threads = 2;
  int steps = 300;
  uint64_t seed = 1;
};

void RunRollout(const RolloutOptions& o) {
  const sim::EnvAssembly assembly(
      EnvParamsFor(o.choice, o.config, o.overrides, ""));
  const sim::EnvParams& params = assembly.params();
  const std::unique_ptr<sim::BatchedEnv> batch_owner =
      assembly.MakeBatch(o.envs, o.threads, o.seed);
  sim::BatchedEnv& batch = *batch_owner;
  const sim::ObservationLayout& l = batch.layout();
  ControllerChoice choice = o.choice;
  if (choice.policy.empty() && choice.controller.empty())
    choice.controller = "scripted";
  const sim::ControllerFactory factory = MakeControllerFactory(
      choice, assembly, params.PolicyRate(), kUseRollout, o.seed);
  const sim::ControlContext context = sim::ControlContextFor(params);
  std::vector<std::unique_ptr<sim::Controller>> controllers;
  for (int i = 0; i < o.envs; ++i) {
    controllers.push_back(factory());
    controllers.back()->Reset(context);
  }
  const sim::ActionSpace& space = batch.action_space();
  std::vector<float> actions(o.envs * space.dim(), 0.0f);
  std::vector<double> obs(l.obs_dim), act(sim::kNumHandJoints);
  std::vector<double> rotation(o.envs, 0), term_sums(sim::kNumRewardTerms, 0);
  double reward_sum = 0;
  long dones = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int t = 0; t < o.steps; ++t) {
    for (int i = 0; i < o.envs; ++i) {
      for (int j = 0; j < l.obs_dim; ++j)
        obs[j] = batch.buffers().obs[i * l.obs_dim + j];
      // The simulation knows the lid angle; the MPC replans from it (as in
      // `eval`), policies ignore it.
      const sim::LidEnv& env = batch.env(i);
      controllers[i]->Observe(sim::SimulatedFeedback(env.scene(), env.data()));
      controllers[i]->Act(l, obs.data(), act.data());
      space.Reduce(act.data(), &actions[i * space.dim()]);
    }
    batch.Step(actions.data());
    const auto& b = batch.buffers();
    for (int i = 0; i < o.envs; ++i) {
      rotation[i] += b.lid_delta[i];
      reward_sum += b.reward[i];
      for (int k = 0; k < sim::kNumRewardTerms; ++k)
        term_sums[k] += b.reward_terms[i * sim::kNumRewardTerms + k];
      if (b.terminated[i] || b.truncated[i]) {
        ++dones;
        controllers[i]->Reset(context);
      }
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  double mean_rotation = 0;
  for (double r : rotation) mean_rotation += r / o.envs;
  const long total = static_cast<long>(o.steps) * o.envs;
  std::printf(
      "rollout: %s controller, %s lid r=%.3f m, reward %s, %d envs x %d "
      "steps\n",
      ControllerLabel(choice).c_str(),
      sim::LidShapeName(params.scene.lid.shape).c_str(),
      params.scene.lid.radius,
      sim::RewardVariantName(params.reward.variant).c_str(), o.envs, o.steps);
  std::printf(
      "  lid rotation per env: %.3f rad (RS %.5f rad/step), episodes ended "
      "%ld, "
      "physics resets %ld\n",
      mean_rotation, mean_rotation / o.steps, dones,
      batch.info().physics_resets);
  std::printf("  mean reward/step %.4f:", reward_sum / total);
  for (int k = 0; k < sim::kNumRewardTerms; ++k)
    if (term_sums[k] != 0)
      std::printf(" %s %.4f", sim::RewardTermName(k), term_sums[k] / total);
  // Simulated seconds per wall second compare across policy rates.
  std::printf("\n  %.0f policy steps/s (%.1f sim-s/s) on %d threads\n",
              total / seconds, total * params.PolicyDt() / seconds, o.threads);
  if (const std::string said = controllers[0]->Summary(); !said.empty())
    std::printf("  env 0: %s\n", said.c_str());
  std::printf("  observation layout: %s\n", l.Describe().c_str());
}

}  // namespace

void RegisterEnvCommands(CLI::App& app) {
  CLI::App* env = app.add_subcommand("env", "run the lid-twisting environment");
  env->require_subcommand(1);
  auto o = std::make_shared<RolloutOptions>();
  CLI::App* rollout =
      env->add_subcommand("rollout", "run a controller and summarize");
  rollout->add_option("--config", o->config, "YAML config (configs/*.yaml)");
  rollout->add_option("--set", o->overrides,
                      "override: key=value (repeatable)");
  AddControllerOptions(*rollout, o->choice, kUseRollout);
  rollout->add_option("--envs", o->envs, "number of environments")
      ->check(CLI::Range(1, common::kMaxEnvs));
  rollout->add_option("--threads", o->threads, "worker threads")
      ->check(CLI::Range(1, common::kMaxThreads));
  rollout->add_option("--steps", o->steps, "policy steps")
      ->check(CLI::Range(1, 100000000));
  rollout->add_option("--seed", o->seed, "random seed")->check(Seed());
  rollout->callback([o] { RunRollout(*o); });
}

}  // namespace t2m::apps
