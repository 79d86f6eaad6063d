// Which controller a command runs (--policy, or --controller scripted |
// gait | zero with an optional --trajectory), built for one env config and
// control rate. Shared by `eval` and `deploy`.
#ifndef T2M_APPS_CONTROLLER_CHOICE_H_
#define T2M_APPS_CONTROLLER_CHOICE_H_

#include <CLI/CLI.hpp>
#include <string>

#include "sim/evaluator.h"

namespace t2m::apps {

struct ControllerChoice {
  std::string policy;      // a trained policy (.pt)
  std::string controller;  // scripted | gait | zero
  std::string trajectory;  // gait: a trajectory.csv instead of solving
};

void AddControllerOptions(CLI::App& command, ControllerChoice& choice);

// Throws std::invalid_argument unless exactly one of policy/controller is
// set (and the policy fits this env's observation). `control_rate` (Hz)
// is the rate Act() will be called at (the env's 60, or deploy's 10).
sim::ControllerFactory MakeControllerFactory(const ControllerChoice& choice,
                                             const sim::EnvParams& env,
                                             double control_rate);

// A short label for tables ("scripted", "gait", the policy path).
std::string ControllerLabel(const ControllerChoice& choice);

}  // namespace t2m::apps

#endif  // T2M_APPS_CONTROLLER_CHOICE_H_
