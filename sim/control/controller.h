// The interface every controller implements (learned policies in rl/, the
// gait tracker in optimization/, scripted motions here), so that one
// evaluator and one hardware bridge run them all.
#ifndef T2M_SIM_CONTROL_CONTROLLER_H_
#define T2M_SIM_CONTROL_CONTROLLER_H_

#include <functional>
#include <memory>
#include <string>

#include "sim/scene/scene.h"
#include "sim/task/env_params.h"
#include "sim/task/observation_layout.h"

namespace t2m::sim {

// How the env (or the hand bridge) turns an action into joint targets, given
// to a controller at every reset: a controller that plans joint targets
// inverts exactly this, instead of keeping its own copy of the settings.
struct ControlContext {
  double policy_dt = 1.0 / 60;  // s between two Act() calls
  double action_scale = 0.1;    // rad of target motion per unit action
  double ema = 0.75;            // η of the action smoothing (ActionFilter)
};
// The env's settings, at its own policy rate or at `rate` (Hz, e.g. 10 for
// deployment) when given.
ControlContext ControlContextFor(const EnvParams& env, double rate = 0);

// What a controller may measure beyond the actor observation: the lid's
// angle, which a simulation knows (and hwsim publishes) but the real hand
// does not. Policies and the open-loop gait ignore it; the MPC replans from
// it, or estimates it when it is unknown.
struct ControlFeedback {
  bool lid_angle_known = false;
  double lid_angle = 0;  // rad, counter-clockwise (opening) positive
};

// What a simulation measures: the lid's angle from its hinge.
ControlFeedback SimulatedFeedback(const Scene& scene, const mjData* data);

class Controller {
 public:
  virtual ~Controller() = default;
  // Called at the start of every episode.
  virtual void Reset(const ControlContext& /*context*/) {}
  // Called before every Act with what is measured besides the observation.
  virtual void Observe(const ControlFeedback& /*feedback*/) {}
  // obs: the raw actor observation (layout as given); writes 22 actions in
  // [-1, 1].
  virtual void Act(const ObservationLayout& layout, const double* obs,
                   double* action) = 0;
  // What the controller has to say about its run so far (e.g. the MPC's
  // re-solves); empty for most.
  virtual std::string Summary() const { return {}; }
};

// Makes one controller per agent or episode (they may keep state).
using ControllerFactory = std::function<std::unique_ptr<Controller>()>;

}  // namespace t2m::sim

#endif  // T2M_SIM_CONTROL_CONTROLLER_H_
