// Factories of the controllers that need no solver: zero, random,
// gaussian, scripted.
#include <atomic>
#include <memory>

#include "apps/controllers/controller_registry.h"
#include "sim/control/reference_controllers.h"
#include "sim/control/scripted_twist.h"

namespace t2m::apps {

sim::ControllerFactory MakeZeroControllers(const ControllerRequest&) {
  return [] { return std::make_unique<sim::ZeroController>(); };
}

namespace {

sim::ControllerFactory RandomFactory(const ControllerRequest& request,
                                     bool gaussian) {
  // Each controller made draws its own stream from the request's seed.
  auto made = std::make_shared<std::atomic<uint64_t>>(0);
  return [made, seed = request.seed, gaussian] {
    return std::make_unique<sim::RandomController>(seed * 7919 + (*made)++,
                                                   gaussian);
  };
}

}  // namespace

sim::ControllerFactory MakeRandomControllers(const ControllerRequest& request) {
  return RandomFactory(request, false);
}

sim::ControllerFactory MakeGaussianControllers(
    const ControllerRequest& request) {
  return RandomFactory(request, true);
}

sim::ControllerFactory MakeScriptedControllers(
    const ControllerRequest& request) {
  return [scene = request.env->shared_scene(),
          pregrasp = request.env->pregrasp()] {
    return std::make_unique<sim::ScriptedTwistController>(*scene, pregrasp);
  };
}

}  // namespace t2m::apps
