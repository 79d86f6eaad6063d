// The model-based controller: tracks an optimized gait in the environment
// through the env's own action interface. It closes from the pre-grasp onto
// the first knot, then plays the cycle with the phase taken from time,
// interpolating joint targets between knots. Open loop in the lid angle
// (the observation has none), like a policy that sees only touch.
#ifndef T2M_OPTIMIZATION_TRACKING_GAIT_CONTROLLER_H_
#define T2M_OPTIMIZATION_TRACKING_GAIT_CONTROLLER_H_

#include "optimization/gait/gait_params.h"
#include "optimization/gait/gait_trajectory.h"
#include "sim/control/controller.h"
#include "sim/task/env_params.h"

namespace t2m::optimization {

// The control rate, action scale and smoothing come from the ControlContext
// at every Reset (the env's, or the hand bridge's at its rate).
struct GaitControllerParams {
  double approach_time = 0.3;  // s from the pre-grasp to the first knot
  // > 1 plays the gait this many times slower, < 1 faster (joints that
  // cannot keep up lag: the sampling MPC's nominal may be played so); 0
  // (default) picks the slow-down the control rate needs (TimeScaleFor).
  double time_scale = 0;
};

// The gait at its optimized speed (time_scale 1), as the tuner scores it and
// the demonstrations record it.
inline GaitControllerParams AtOptimizedSpeed() {
  GaitControllerParams p;
  p.time_scale = 1;
  return p;
}

// The slow-down a control rate needs: the gait's fastest joint against
// what the action interface can move per step (with 20% margin), >= 1.
double TimeScaleFor(const GaitTrajectory& gait,
                    const sim::ControlContext& context);

// Joint targets at `phase` ∈ [0, 1) of the cycle, between knots (linear).
sim::JointValues GaitTargetAt(const GaitTrajectory& gait, double phase);

// The action that makes the env's filtered target (ā = η·a + (1−η)·ā_prev,
// clipped to [−1, 1]) move from `previous` toward `target`; `smoothed` is
// the controller's copy of ā, updated.
void ActionToward(const sim::ControlContext& context,
                  const sim::JointValues& target, const double* previous,
                  sim::JointValues& smoothed, double* action);

class GaitController : public sim::Controller {
 public:
  GaitController(GaitTrajectory gait, const sim::JointValues& pregrasp,
                 const GaitControllerParams& params = {});
  void Reset(const sim::ControlContext& context) override;
  void Act(const sim::ObservationLayout& layout, const double* obs,
           double* action) override;

  // Joint targets at time t (s) since the episode began.
  sim::JointValues TargetAt(double t) const;
  const GaitTrajectory& gait() const { return gait_; }
  // The slow-down in use since the last Reset.
  double time_scale() const { return time_scale_; }

 private:
  GaitTrajectory gait_;
  sim::JointValues pregrasp_;
  GaitControllerParams params_;
  sim::ControlContext context_;
  double time_scale_ = 1;
  int step_ = 0;
  sim::JointValues smoothed_{};  // our copy of the env's EMA-filtered action
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_TRACKING_GAIT_CONTROLLER_H_
