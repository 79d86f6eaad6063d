// The pieces the finger-gaiting NLP is assembled from (as in ifopt/towr):
// the variable layout, the fingertip kinematics every contact constraint
// reads, and GaitConstraint, a block of constraint rows that owns its
// bounds, values and Jacobian entries. GaitProblem stacks the blocks.
#ifndef T2M_OPTIMIZATION_GAIT_CONSTRAINT_H_
#define T2M_OPTIMIZATION_GAIT_CONSTRAINT_H_

#include <array>
#include <vector>

#include "optimization/gait_params.h"
#include "sim/scene/scene.h"

namespace t2m::optimization {

// x = [q_0 … q_{K−1} (22 each), θ_0 … θ_{K−1}, Δ]: joint positions and lid
// angle at each knot, and the lid rotation per cycle (knot K is knot 0 of
// the next cycle: q_K = q_0, θ_K = θ_0 + Δ).
struct GaitLayout {
  static constexpr int kJoints = sim::kNumHandJoints;
  int knots = 0;
  int QIndex(int knot, int joint) const { return kJoints * knot + joint; }
  int ThetaIndex(int knot) const { return kJoints * knots + knot; }
  int DeltaIndex() const { return (kJoints + 1) * knots; }
  int num_variables() const { return (kJoints + 1) * knots + 1; }
};

// What the constraints of one problem share: the lid, the schedule, the
// parameters, and where each finger holds.
struct GaitContext {
  const sim::LidProfile* profile = nullptr;
  const KnotSchedule* schedule = nullptr;
  const GaitNlpParams* params = nullptr;
  GaitLayout layout;
  std::array<double, sim::kNumFingers> contact_angles{};  // rad, lid frame
  double contact_z = 0;  // m, height of the holds
  // The lid angle a hold at (knot, finger) was taken at: θ of the knot the
  // hold began, one cycle back (−Δ) when the hold wraps around.
  double HoldStartAngle(const double* x, int knot, int finger) const;
  // A hold that began before this cycle at a known lid-frame polar angle
  // (the MPC: where the previous plan put the pad). Periodicity would
  // otherwise assume the lid looks the same after turning by Δ, which only
  // the circle does: on a square the wrapped holds would jump along a face.
  std::array<bool, sim::kNumFingers> pinned{};
  std::array<double, sim::kNumFingers> pinned_psi{};  // rad, lid frame
  bool IsPinned(int knot, int finger) const {
    return pinned[finger] && schedule->hold_wraps[knot][finger];
  }
  // The lid-frame polar angle of the rim point a hold keeps: pinned, or
  // φ_f − HoldStartAngle.
  double HoldPsi(const double* x, int knot, int finger) const {
    return IsPinned(knot, finger)
               ? pinned_psi[finger]
               : contact_angles[finger] - HoldStartAngle(x, knot, finger);
  }
};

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

class GaitConstraint {
 public:
  virtual ~GaitConstraint() = default;
  virtual int num_rows() const = 0;
  // The (row, column) of every non-zero, rows counted from 0 within this
  // block; JacobianValues writes the values in this order.
  virtual void Sparsity(std::vector<int>& rows,
                        std::vector<int>& columns) const = 0;
  virtual void Bounds(double* lower, double* upper) const = 0;
  virtual void Values(const double* x, const KnotKinematics& kinematics,
                      double* g) const = 0;
  virtual void JacobianValues(const double* x, const KnotKinematics& kinematics,
                              double* values) const = 0;
  // The variables this block's second derivatives couple (the default: none,
  // a linear block), and Σ_r λ_r ∇²g_r over them as a dense row-major
  // n×n matrix (n = HessianVariables().size()), added into `dense`.
  virtual std::vector<int> HessianVariables() const { return {}; }
  virtual void AddHessian(const double* /*x*/,
                          const KnotKinematics& /*kinematics*/,
                          const double* /*lambda*/, double* /*dense*/) const {}
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_CONSTRAINT_H_
