// Which controller a command runs (--policy, or --controller NAME from the
// registry with an optional --trajectory), built for one assembled env and
// control rate. Shared by `eval`, `env rollout`, `render`, `compare` and
// `deploy`.
#ifndef T2M_APPS_CONTROLLER_CHOICE_H_
#define T2M_APPS_CONTROLLER_CHOICE_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "apps/controllers/controller_registry.h"
#include "sim/eval/evaluator.h"

namespace t2m::apps {

struct ControllerChoice {
  std::string policy;      // a trained policy (.pt)
  std::string controller;  // a name from apps/controllers/controller_registry
  std::string trajectory;  // gait: a trajectory.csv instead of solving
  // --planner-set key=value: the sampling MPC's settings.
  std::vector<std::string> planner_settings;
  // Act() runs against a clock (deploy): the MPC never waits for a plan.
  bool real_time = false;
  // Run a policy on another task version than it trained on (--any-task):
  // the env keeps the policy's interface (rate, tactile input, ...).
  bool any_task = false;
};

// --policy, --controller (the registry's entries that accept `use`) and
// --trajectory.
void AddControllerOptions(CLI::App& command, ControllerChoice& choice,
                          ControllerUse use);

// Throws std::invalid_argument unless exactly one of policy/controller is
// set, the controller is registered for `use` and the policy fits the env's
// observation. `control_rate` (Hz) is the rate Act() will be called at (the
// env's policy rate, or deploy's). `seed` seeds the random controller.
sim::ControllerFactory MakeControllerFactory(const ControllerChoice& choice,
                                             const sim::EnvAssembly& env,
                                             double control_rate,
                                             ControllerUse use,
                                             uint64_t seed = 1);

// The shapes to evaluate: --lid's list, or when --lid is not given the
// shape a --set lid.shape=X names, else every registered shape.
std::string LidListFor(const std::string& lid_option,
                       const std::vector<std::string>& overrides);

// The env a command runs `choice` in. A self-describing policy runs in its
// own training config (its embedded tactile encoder included); a `config`
// given as well must agree with it on the policy's interface
// (sim/task/policy_interface.h; one line naming the first differing key).
// Otherwise `config` (or the defaults when empty). Then `overrides`, then
// lid.shape = `lid_shape` unless it is empty. Throws for an old policy
// file without `config`, saying how to convert it, and for a task version
// the policy was not trained on unless `choice.any_task`, in which case the
// env takes the policy's interface settings.
sim::EnvParams EnvParamsFor(const ControllerChoice& choice,
                            const std::string& config,
                            std::vector<std::string> overrides,
                            const std::string& lid_shape);

// A short label for tables ("scripted", "gait", the policy path).
std::string ControllerLabel(const ControllerChoice& choice);

}  // namespace t2m::apps

#endif  // T2M_APPS_CONTROLLER_CHOICE_H_
