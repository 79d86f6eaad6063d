// Independent verification of an optimized gait: recomputes every
// constraint from the trajectory alone, with MuJoCo forward kinematics and
// sim::LidProfile's exact signed distance (not the NLP's own constraint
// code), so that a solver bug cannot certify itself.
#ifndef T2M_OPTIMIZATION_GAIT_GAIT_CHECK_H_
#define T2M_OPTIMIZATION_GAIT_GAIT_CHECK_H_

#include <string>

#include "optimization/gait/gait_params.h"
#include "optimization/gait/gait_trajectory.h"
#include "sim/scene/scene.h"

namespace t2m::optimization {

struct GaitCheck {
  double hold_depth_error = 0;   // m, |pad depth − squeeze| over holds
  double hold_height_error = 0;  // m, |contact height − target| over holds
  double slip = 0;  // m, lid-frame motion of a holding pad per knot
  // m, least pad clearance over swings beyond what RequiredClearance asks
  // (>= 0 when satisfied).
  double swing_margin = 1e9;
  double joint_limit_excess = 0;  // rad, beyond the joint table's ranges
  double max_joint_velocity = 0;  // rad/s between knots (cyclic)
  double max_lid_velocity = 0;    // rad/s between knots (cyclic)
  int min_holding = 5;            // fewest fingers holding at any knot

  // Every constraint within `tolerance` (m or rad; velocities relative).
  bool Satisfied(const GaitNlpParams& params, double tolerance) const;
  std::string Describe() const;
};

GaitCheck CheckGait(const sim::Scene& scene, const GaitTrajectory& gait);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_GAIT_CHECK_H_
