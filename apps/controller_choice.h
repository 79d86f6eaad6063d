// Which controller a command runs (--policy, or --controller scripted |
// gait | mpc | zero | random with an optional --trajectory), built for one env
// config and control rate. Shared by `eval`, `env rollout`, `render`,
// `compare` and `deploy`.
#ifndef T2M_APPS_CONTROLLER_CHOICE_H_
#define T2M_APPS_CONTROLLER_CHOICE_H_

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "sim/eval/evaluator.h"

namespace t2m::apps {

struct ControllerChoice {
  std::string policy;      // a trained policy (.pt)
  std::string controller;  // scripted | gait | zero | random
  std::string trajectory;  // gait: a trajectory.csv instead of solving
  // Act() runs against a clock (deploy): the MPC never waits for a plan.
  bool real_time = false;
};

void AddControllerOptions(CLI::App& command, ControllerChoice& choice);

// Throws std::invalid_argument unless exactly one of policy/controller is
// set (and the policy fits this env's observation). `control_rate` (Hz)
// is the rate Act() will be called at (the env's 60, or deploy's 10).
// `seed` seeds the random controller (each controller made draws its own
// stream from it).
sim::ControllerFactory MakeControllerFactory(const ControllerChoice& choice,
                                             const sim::EnvParams& env,
                                             double control_rate,
                                             uint64_t seed = 1);

// The env a command runs `choice` in. A self-describing policy runs in its
// own training config (its embedded tactile encoder included); a `config`
// given as well must agree with it on the policy's interface
// (sim/task/policy_interface.h; one line naming the first differing key).
// Otherwise `config` (or the defaults when empty). Then `overrides`, then
// lid.shape = `lid_shape` unless it is empty. Throws for an old policy
// file without `config`, saying how to convert it.
sim::EnvParams EnvParamsFor(const ControllerChoice& choice,
                            const std::string& config,
                            std::vector<std::string> overrides,
                            const std::string& lid_shape);

// A short label for tables ("scripted", "gait", the policy path).
std::string ControllerLabel(const ControllerChoice& choice);

}  // namespace t2m::apps

#endif  // T2M_APPS_CONTROLLER_CHOICE_H_
