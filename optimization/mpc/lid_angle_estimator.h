// The lid's angle from the hand alone, for a hand without a lid sensor (the
// real Shadow Hand): a pad that holds the lid without slipping turns with
// it, so each update adds the mean change of the holding pads' polar angle
// about the lid's axis (forward kinematics of the measured joints). It
// over-reads when pads slip, and drifts; the MPC uses it only where no lid
// angle is measured.
#ifndef T2M_OPTIMIZATION_MPC_LID_ANGLE_ESTIMATOR_H_
#define T2M_OPTIMIZATION_MPC_LID_ANGLE_ESTIMATOR_H_

#include <array>

#include "sim/scene/scene.h"

namespace t2m::optimization {

class LidAngleEstimator {
 public:
  explicit LidAngleEstimator(const sim::Scene& scene);  // must outlive this

  void Reset(double angle, const sim::JointValues& q);
  // `holding[f]`: finger f holds the lid now (the plan's contact schedule).
  double Update(const sim::JointValues& q,
                const std::array<bool, sim::kNumFingers>& holding);
  double angle() const { return angle_; }

 private:
  void PadAngles(const sim::JointValues& q,
                 std::array<double, sim::kNumFingers>& out);

  const sim::Scene& scene_;
  sim::DataPtr data_;
  double center_[2] = {0, 0};  // the lid's axis (m, world x, y)
  double angle_ = 0;
  std::array<double, sim::kNumFingers> last_{};
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_MPC_LID_ANGLE_ESTIMATOR_H_
