// Where a hold that runs on into a new horizon keeps the lid: the lid-frame
// polar angle ψ of the rim point under a fingertip, from forward kinematics
// of joint positions (measured, or a plan's targets), as the NLP's hold
// constraint places it (the pad's capsule axis at the rim point moved out
// along the normal). ψ is found by Gauss-Newton along the rim, so on a
// polygon it is the foot point on the face, not the tip's polar angle.
#ifndef T2M_OPTIMIZATION_GAIT_HOLD_LOCATOR_H_
#define T2M_OPTIMIZATION_GAIT_HOLD_LOCATOR_H_

#include "optimization/gait/gait_params.h"
#include "sim/scene/scene.h"

namespace t2m::optimization {

class HoldLocator {
 public:
  // `scene` must outlive this.
  HoldLocator(const sim::Scene& scene, const GaitNlpParams& params);

  // ψ (rad, lid frame) of finger `finger`'s pad with the hand at `q` and
  // the lid at `lid_angle` (rad).
  double Psi(const sim::JointValues& q, double lid_angle, int finger);

 private:
  const sim::Scene& scene_;
  sim::DataPtr data_;
  double offset_ = 0;  // m, the hold constraint's capsule-axis offset
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_HOLD_LOCATOR_H_
