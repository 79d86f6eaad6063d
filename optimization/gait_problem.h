// The finger-gaiting NLP's mathematics, independent of any solver: the
// variable layout, objective, constraints and their exact sparse Jacobian
// (MuJoCo site Jacobians for the hand, closed forms for the rim). The Ipopt
// adapter (gait_nlp.cc) and the finite-difference test both use it.
//
// Variables x = [q_0 … q_{K−1} (22 each), θ_0 … θ_{K−1}, Δ]: joint positions
// and lid angle at each knot, and the lid rotation per cycle (knot K is knot
// 0 of the next cycle: q_K = q_0, θ_K = θ_0 + Δ).
// Constraints, in order:
//   hold  (3 rows per holding finger and knot): the capsule centre sits on
//         the rim contact point fixed in the lid frame since the hold began
//         (no slip): c = p(q_k) − R(θ_k)·P(φ_f − θ_start) = 0.
//   swing (1 row per swinging finger and knot): clearance of the capsule
//         centre from the lid ≥ r_tip + swing_clearance.
//   rate  (23 rows per knot pair, cyclic): q_{k+1} − q_k and θ_{k+1} − θ_k
//         within ±v_max·dt.
#ifndef T2M_OPTIMIZATION_GAIT_PROBLEM_H_
#define T2M_OPTIMIZATION_GAIT_PROBLEM_H_

#include <vector>

#include "optimization/gait_params.h"
#include "sim/scene/scene.h"

namespace t2m::optimization {

class GaitProblem {
 public:
  GaitProblem(const sim::Scene& scene, const GaitSchedule& gait,
              const GaitNlpParams& params);

  int num_variables() const { return n_; }
  int num_constraints() const { return static_cast<int>(rows_.size()); }
  int num_jacobian_nonzeros() const {
    return static_cast<int>(jac_rows_.size());
  }
  const KnotSchedule& schedule() const { return schedule_; }
  const GaitNlpParams& params() const { return params_; }

  int QIndex(int knot, int joint) const { return kJoints * knot + joint; }
  int ThetaIndex(int knot) const { return kJoints * knots_ + knot; }
  int DeltaIndex() const { return (kJoints + 1) * knots_; }

  void Bounds(double* x_lower, double* x_upper, double* g_lower,
              double* g_upper) const;
  // A near-feasible start: the lid ramped by initial_rotation, holding
  // fingers placed by grasp IK, swinging ones hovering.
  std::vector<double> InitialGuess() const;

  double Objective(const double* x) const;
  void ObjectiveGradient(const double* x, double* gradient) const;
  void Constraints(const double* x, double* g);
  // Sparsity (row, column), fixed; values in the same order.
  const std::vector<int>& JacobianRows() const { return jac_rows_; }
  const std::vector<int>& JacobianColumns() const { return jac_cols_; }
  void JacobianValues(const double* x, double* values);

  GaitTrajectory ToTrajectory(const double* x) const;

 private:
  static constexpr int kJoints = sim::kNumHandJoints;
  enum class RowType { kHold, kSwing, kJointRate, kLidRate };
  struct Row {
    RowType type;
    int knot, finger_or_joint, axis;  // axis: 0..2 for hold rows
  };
  // Kinematics of every knot for x (cached until x changes).
  void UpdateKinematics(const double* x);
  // Lid-frame contact point of a hold and the lid angle it was taken at.
  double HoldStartAngle(const double* x, int knot, int finger) const;

  const sim::Scene& scene_;
  GaitNlpParams params_;
  GaitSchedule gait_;
  KnotSchedule schedule_;
  int knots_, n_;
  std::array<double, sim::kNumFingers> contact_angles_{};
  std::array<std::vector<int>, sim::kNumFingers> finger_joints_;
  double contact_z_ = 0;
  std::vector<Row> rows_;
  std::vector<int> jac_rows_, jac_cols_;
  sim::DataPtr data_;
  std::vector<double> cached_x_;
  std::vector<double> tip_pos_;  // [k][f][3]
  std::vector<double> tip_jac_;  // [k][f][3][finger joints], packed by 5
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_PROBLEM_H_
