// The fingertip kinematics every contact constraint of the gait NLP reads:
// per knot and finger, the capsule centre, its Jacobian and its Hessian.
#ifndef T2M_OPTIMIZATION_GAIT_KNOT_KINEMATICS_H_
#define T2M_OPTIMIZATION_GAIT_KNOT_KINEMATICS_H_

#include <array>
#include <vector>

#include "optimization/gait/gait_layout.h"
#include "sim/scene/scene.h"

namespace t2m::optimization {

// Capsule-centre position and its Jacobian over the finger's joints, for
// every knot and finger, at one x (recomputed only when x changes).
class KnotKinematics {
 public:
  KnotKinematics(const sim::Scene& scene, int knots);
  void Update(const GaitLayout& layout, const double* x);
  const double* TipPosition(int knot, int finger) const {
    return &tip_pos_[(knot * sim::kNumFingers + finger) * 3];
  }
  // Row-major [3][kMaxFingerJoints]: columns follow FingerJoints(finger).
  const double* TipJacobian(int knot, int finger) const {
    return &tip_jac_[(knot * sim::kNumFingers + finger) * 3 * kMaxFingerJoints];
  }
  // Row-major [3][kMaxFingerJoints][kMaxFingerJoints]: ∂²p_a/∂q_i∂q_j.
  const double* TipHessian(int knot, int finger) const {
    return &tip_hess_[(knot * sim::kNumFingers + finger) * kHessianSize];
  }
  static constexpr int kMaxFingerJoints = 5;
  static constexpr int kHessianSize = 3 * kMaxFingerJoints * kMaxFingerJoints;
  const std::vector<int>& FingerJoints(int finger) const {
    return finger_joints_[finger];
  }

 private:
  const sim::Scene& scene_;
  sim::DataPtr data_;
  std::array<std::vector<int>, sim::kNumFingers> finger_joints_;
  std::vector<double> cached_x_, tip_pos_, tip_jac_, tip_hess_;
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_KNOT_KINEMATICS_H_
