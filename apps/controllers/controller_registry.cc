#include "apps/controllers/controller_registry.h"

#include <stdexcept>

#include "common/name_lists.h"

namespace t2m::apps {

const std::vector<ControllerEntry>& ControllerRegistry() {
  // One line per controller; the order is the order of every help text.
  static const std::vector<ControllerEntry> registry = {
      {"scripted", "a keyframed squeeze-and-twist (sim/control)",
       kUseEverywhere, false, MakeScriptedControllers},
      {"gait", "the Ipopt finger gait, played open loop (optimization/)",
       kUseEverywhere | kUseDemos, true, MakeGaitControllers},
      {"mpc", "the gait NLP re-solved from the measured lid angle",
       kUseEverywhere | kUseDemos, true, MakeMpcControllers},
      {"receding",
       "the gait NLP over a receding non-periodic horizon from the measured "
       "state (--planner-set)",
       kUseEverywhere | kUseDemos, true, MakeRecedingMpcControllers, true},
      {"sampling",
       "predictive sampling on the env's MuJoCo model around the gait "
       "(--planner-set)",
       kUseEverywhere | kUseDemos, true, MakeSamplingControllers, true},
      {"zero", "no motion: holds the pre-grasp", kUseEverywhere, false,
       MakeZeroControllers},
      {"random", "uniform random actions in [-1, 1]", kUseEverywhere, false,
       MakeRandomControllers},
      {"gaussian",
       "N(0, 1) actions clipped to [-1, 1], an untrained PPO actor's "
       "(throughput)",
       kUseEverywhere, false, MakeGaussianControllers},
  };
  return registry;
}

namespace {

std::vector<std::string> NamesFor(ControllerUse use) {
  std::vector<std::string> names;
  for (const ControllerEntry& e : ControllerRegistry())
    if (e.uses & use) names.push_back(e.name);
  return names;
}

}  // namespace

const ControllerEntry& FindController(const std::string& name,
                                      ControllerUse use) {
  for (const ControllerEntry& e : ControllerRegistry())
    if (e.name == name && (e.uses & use)) return e;
  throw std::invalid_argument("--controller '" + name + "': expected " +
                              common::OrList(NamesFor(use)));
}

std::string ControllerChoices(ControllerUse use) {
  return common::Joined(NamesFor(use), " | ");
}

}  // namespace t2m::apps
