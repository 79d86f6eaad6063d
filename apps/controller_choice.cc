#include "apps/controller_choice.h"

#include <spdlog/spdlog.h>

#include <memory>

#include "rl/policy_controller.h"
#include "rl/policy_file.h"
#include "sim/task/env_config.h"
#include "sim/task/policy_interface.h"

namespace t2m::apps {

void AddControllerOptions(CLI::App& command, ControllerChoice& choice,
                          ControllerUse use) {
  command.add_option("--policy", choice.policy,
                     "trained policy (runs/<name>/policy.pt)");
  command.add_option("--controller", choice.controller,
                     ControllerChoices(use) + " (instead of --policy)");
  command.add_option("--trajectory", choice.trajectory,
                     "gait trajectory.csv for --controller gait (default: "
                     "solve the gait NLP)");
  command.add_option("--planner-set", choice.planner_settings,
                     "key=value for --controller sampling (rollouts, horizon, "
                     "iterations, threads, noise_std, nominal, ...) or "
                     "receding (replan_knots, terminal_weight, "
                     "hand_velocity_limits, ...); docs/config.md");
  command.add_flag("--any-task", choice.any_task,
                   "run --policy on a task version it was not trained on "
                   "(keeping its control rate and tactile input)");
}

std::string LidListFor(const std::string& lid_option,
                       const std::vector<std::string>& overrides) {
  if (!lid_option.empty()) return lid_option;
  std::string from_set;
  for (const std::string& o : overrides)
    if (o.rfind("lid.shape=", 0) == 0) from_set = o.substr(10);
  return from_set.empty() ? sim::AllLidShapesList() : from_set;
}

sim::EnvParams EnvParamsFor(const ControllerChoice& choice,
                            const std::string& config,
                            std::vector<std::string> overrides,
                            const std::string& lid_shape) {
  if (!lid_shape.empty()) {
    // Two answers to "which lid" would let the last one win silently.
    for (const std::string& o : overrides)
      if (o.rfind("lid.shape=", 0) == 0 && o.substr(10) != lid_shape) {
        std::string error = "--lid " + lid_shape;
        error += " and --set " + o;
        throw std::invalid_argument(error + " name different lids: give one");
      }
    overrides.push_back("lid.shape=" + lid_shape);
  }
  auto from_file = [&] {
    return config.empty() ? sim::ParseEnvConfig("", overrides)
                          : sim::LoadEnvConfig(config, overrides);
  };
  if (choice.policy.empty()) return from_file();
  const rl::PolicyMetadata metadata =
      rl::ReadPolicyFile(choice.policy).metadata;
  if (metadata.empty()) {
    if (!config.empty()) return from_file();
    throw std::invalid_argument(
        "policy '" + choice.policy +
        "' carries no training config (written before policies described "
        "themselves): give --config <its config.yaml>, or embed it once with "
        "`tac2motion policy convert " +
        choice.policy + " --config <its config.yaml>`");
  }
  const std::string source = choice.policy + " (its training config)";
  const sim::EnvParams trained =
      sim::ParseEnvConfig(metadata.env_config, {}, source);
  sim::EnvParams env = config.empty() ? sim::ParseEnvConfig(metadata.env_config,
                                                            overrides, source)
                                      : from_file();
  if (trained.task_version != env.task_version) {
    const std::string what =
        "policy '" + choice.policy + "' was trained on task v" +
        std::to_string(trained.task_version) + ", this env is task v" +
        std::to_string(env.task_version);
    if (!choice.any_task)
      throw std::invalid_argument(
          what +
          ": give --any-task to evaluate it there anyway (it keeps "
          "its own control rate and tactile input)");
    sim::AdoptPolicyInterface(trained, env);
    spdlog::warn("{} (--any-task: the env keeps the policy's interface)", what);
  }
  const std::string difference = sim::FirstInterfaceDifference(trained, env);
  if (!difference.empty())
    throw std::invalid_argument(
        (config.empty() ? std::string("--set") : "--config " + config) +
        " contradicts what policy '" + choice.policy +
        "' was trained with: " + difference);
  // The encoder the policy was trained with, wherever this runs from.
  if (!metadata.encoder_bytes.empty())
    env.tactile.encoder = rl::EmbeddedEncoderName(choice.policy);
  return env;
}

std::string ControllerLabel(const ControllerChoice& choice) {
  return choice.policy.empty() ? choice.controller : choice.policy;
}

sim::ControllerFactory MakeControllerFactory(const ControllerChoice& choice,
                                             const sim::EnvAssembly& env,
                                             double control_rate,
                                             ControllerUse use, uint64_t seed) {
  if (choice.policy.empty() == choice.controller.empty())
    throw std::invalid_argument("give exactly one of --policy or --controller");
  if (!choice.policy.empty()) {
    // Was: ignored silently (issue 60).
    if (!choice.planner_settings.empty())
      throw std::invalid_argument(
          "--planner-set is for --controller sampling or receding, not a "
          "--policy");
    if (!choice.trajectory.empty())
      throw std::invalid_argument(
          "--trajectory is for a model-based --controller, not a --policy");
    const int obs_dim = env.layout().obs_dim;
    rl::PolicyController check(choice.policy, obs_dim);  // fail early
    return [path = choice.policy, obs_dim] {
      return std::make_unique<rl::PolicyController>(path, obs_dim);
    };
  }
  const ControllerEntry& entry = FindController(choice.controller, use);
  if (!choice.planner_settings.empty() && !entry.takes_planner_settings)
    throw std::invalid_argument(
        "--planner-set is for --controller sampling or receding, not " +
        choice.controller);
  ControllerRequest request;
  request.env = &env;
  request.control_rate = control_rate;
  request.seed = seed;
  request.trajectory = choice.trajectory;
  request.real_time = choice.real_time;
  request.planner_settings = choice.planner_settings;
  return entry.make(request);
}

}  // namespace t2m::apps
