// The model-based controller: tracks an optimized gait in the environment
// through the env's own action interface. It closes from the pre-grasp onto
// the first knot, then plays the cycle with the phase taken from time,
// interpolating joint targets between knots. Open loop in the lid angle
// (the observation has none), like a policy that sees only touch.
#ifndef T2M_OPTIMIZATION_GAIT_CONTROLLER_H_
#define T2M_OPTIMIZATION_GAIT_CONTROLLER_H_

#include "optimization/gait_params.h"
#include "sim/controller.h"
#include "sim/env_params.h"

namespace t2m::optimization {

struct GaitControllerParams {
  double policy_dt = 1.0 / 60;  // s per Act() call (the env's policy step)
  double approach_time = 0.3;   // s from the pre-grasp to the first knot
  double action_scale = 0.1;    // must match the env's control.action_scale
  double ema = 0.75;            // the env's control.ema, compensated for
  // >= 1 plays the gait this many times slower: for control rates whose
  // per-step action bound cannot follow the gait's joint speeds (10 Hz).
  double time_scale = 1.0;
};

// The slow-down a control rate needs: the gait's fastest joint against
// what the action interface can move per step (with 20% margin), >= 1.
double TimeScaleFor(const GaitTrajectory& gait,
                    const GaitControllerParams& params);

// The env's control settings as tracker settings.
GaitControllerParams TrackerParamsFor(const sim::EnvParams& env);

class GaitController : public sim::Controller {
 public:
  GaitController(GaitTrajectory gait, const HandPose& pregrasp,
                 const GaitControllerParams& params = {});
  void Reset() override;
  void Act(const sim::ObservationLayout& layout, const double* obs,
           double* action) override;

  // Joint targets at time t (s) since the episode began.
  HandPose TargetAt(double t) const;
  const GaitTrajectory& gait() const { return gait_; }

 private:
  GaitTrajectory gait_;
  HandPose pregrasp_;
  GaitControllerParams params_;
  int step_ = 0;
  HandPose smoothed_{};  // our copy of the env's EMA-filtered action
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_CONTROLLER_H_
