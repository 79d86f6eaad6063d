// The model-based and reference controllers a command can run by name
// (`--controller NAME`), as a registry in the manner of mujoco_mpc's
// tasks.cc: one entry per controller, in controller_registry.cc, with its
// factory in a file of its own. Every command's --controller choices, help
// and validation come from here. (Learned policies are `--policy FILE`.)
// Adding a controller: its class where its dependencies live (sim/control,
// optimization/, rl/), a factory file here, one line in
// ControllerRegistry(); tests/apps/controller_registry_test.cc then runs it.
#ifndef T2M_APPS_CONTROLLERS_CONTROLLER_REGISTRY_H_
#define T2M_APPS_CONTROLLERS_CONTROLLER_REGISTRY_H_

#include <cstdint>
#include <string>
#include <vector>

#include "sim/control/controller.h"
#include "sim/task/env_assembly.h"

namespace t2m::apps {

// The commands that take --controller; an entry says which accept it.
enum ControllerUse : unsigned {
  kUseEval = 1u << 0,     // eval, compare
  kUseRollout = 1u << 1,  // env rollout
  kUseRender = 1u << 2,   // render
  kUseDeploy = 1u << 3,   // deploy (real time, over DDS)
  kUseDemos = 1u << 4,    // gait --controller: records demos for the hybrid
  kUseEverywhere = kUseEval | kUseRollout | kUseRender | kUseDeploy,
};

// What a factory is built for.
struct ControllerRequest {
  const sim::EnvAssembly* env = nullptr;
  double control_rate = 60;  // Hz at which Act() will be called
  uint64_t seed = 1;         // for stochastic controllers
  std::string trajectory;    // a gait trajectory.csv instead of solving
  bool real_time = false;    // Act() runs against a clock (deploy)
  // --planner-set key=value (the sampling MPC's settings).
  std::vector<std::string> planner_settings;
};

struct ControllerEntry {
  std::string name;
  std::string help;  // one line
  unsigned uses = kUseEverywhere;
  bool takes_trajectory = false;
  // Called once per command and lid: may solve (the gait NLP) before it
  // returns the factory that makes one controller per agent.
  sim::ControllerFactory (*make)(const ControllerRequest& request) = nullptr;
  // Takes --planner-set key=value (the request's planner_settings).
  bool takes_planner_settings = false;
};

const std::vector<ControllerEntry>& ControllerRegistry();
// Throws std::invalid_argument "--controller 'x': expected scripted, gait,
// mpc, zero or random" unless an entry of that name accepts `use`.
const ControllerEntry& FindController(const std::string& name,
                                      ControllerUse use);
// "scripted | gait | mpc | zero | random" for help texts.
std::string ControllerChoices(ControllerUse use);

// The factories (one file each family).
sim::ControllerFactory MakeZeroControllers(const ControllerRequest& request);
sim::ControllerFactory MakeRandomControllers(const ControllerRequest& request);
sim::ControllerFactory MakeGaussianControllers(
    const ControllerRequest& request);
sim::ControllerFactory MakeScriptedControllers(
    const ControllerRequest& request);
sim::ControllerFactory MakeGaitControllers(const ControllerRequest& request);
sim::ControllerFactory MakeMpcControllers(const ControllerRequest& request);
sim::ControllerFactory MakeRecedingMpcControllers(
    const ControllerRequest& request);
sim::ControllerFactory MakeSamplingControllers(
    const ControllerRequest& request);

}  // namespace t2m::apps

#endif  // T2M_APPS_CONTROLLERS_CONTROLLER_REGISTRY_H_
