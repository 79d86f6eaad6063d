// The finger-gaiting NLP's mathematics, independent of any solver: the
// variables (GaitLayout), the objective, and the constraints, assembled from
// one block per contact (HoldConstraint / SwingConstraint per finger and
// knot) and per knot pair (JointRateConstraint, LidRateConstraint), with
// the exact sparse Jacobian (MuJoCo site Jacobians for the hand, closed
// forms for the rim). The Ipopt adapter (gait_nlp.cc) and the
// finite-difference test both use it.
#ifndef T2M_OPTIMIZATION_GAIT_PROBLEM_H_
#define T2M_OPTIMIZATION_GAIT_PROBLEM_H_

#include <memory>
#include <vector>

#include "optimization/gait_constraint.h"
#include "optimization/gait_params.h"
#include "optimization/gait_trajectory.h"
#include "sim/scene/scene.h"

namespace t2m::optimization {

class GaitProblem {
 public:
  GaitProblem(const sim::Scene& scene, const GaitSchedule& gait,
              const GaitNlpParams& params);
  GaitProblem(const GaitProblem&) = delete;  // the blocks point into it
  GaitProblem& operator=(const GaitProblem&) = delete;

  int num_variables() const { return context_.layout.num_variables(); }
  int num_constraints() const { return num_rows_; }
  int num_jacobian_nonzeros() const {
    return static_cast<int>(jac_rows_.size());
  }
  const KnotSchedule& schedule() const { return schedule_; }
  const GaitNlpParams& params() const { return params_; }
  const GaitLayout& layout() const { return context_.layout; }

  int QIndex(int knot, int joint) const {
    return context_.layout.QIndex(knot, joint);
  }
  int ThetaIndex(int knot) const { return context_.layout.ThetaIndex(knot); }
  int DeltaIndex() const { return context_.layout.DeltaIndex(); }

  // Where the cycle starts (the MPC's measured state): the lid at
  // `lid_angle` (rad; the holds land on the faces as they are then) and, with
  // `hand`, knot 0 pulled toward it by hand_weight·|q_0 − hand|² (rad²).
  // Default: lid at 0, no pull (the open-loop gait).
  // With `held`, the holds that began before the cycle keep those rim points.
  void SetStart(double lid_angle, const sim::JointValues* hand,
                double hand_weight, const HeldContacts* held = nullptr);
  double start_angle() const { return start_angle_; }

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

  // The exact Hessian of the Lagrangian σ·∇²f + Σ_r λ_r ∇²g_r (objective
  // constant, rate rows linear, contact rows from the fingertips' second
  // derivatives and the rim's curvature): fixed lower-triangle sparsity
  // (row ≥ column), values in the same order (gait_problem_hessian.cc).
  const std::vector<int>& HessianRows() const { return hess_rows_; }
  const std::vector<int>& HessianColumns() const { return hess_cols_; }
  void HessianValues(const double* x, double sigma, const double* lambda,
                     double* values);

 private:
  static constexpr int kJoints = GaitLayout::kJoints;
  // One constraint block and where its rows and Jacobian entries start.
  struct Block {
    std::unique_ptr<GaitConstraint> constraint;
    int first_row = 0, first_nonzero = 0;
  };
  void AddBlock(std::unique_ptr<GaitConstraint> constraint);
  void BuildHessianStructure();

  const sim::Scene& scene_;
  GaitNlpParams params_;
  GaitSchedule gait_;
  KnotSchedule schedule_;
  GaitContext context_;
  KnotKinematics kinematics_;
  std::vector<Block> blocks_;
  int num_rows_ = 0;
  double start_angle_ = 0, hand_weight_ = 0;
  sim::JointValues start_hand_{};
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<int> hess_rows_, hess_cols_;
  // The objective's constant Hessian as (entry, value); per block, the entry
  // of each local (i, j) of its dense Hessian, −1 above the diagonal.
  std::vector<std::pair<int, double>> objective_hessian_;
  std::vector<std::vector<int>> block_hessian_entries_;
  std::array<int, kJoints> hand_hessian_entries_{};  // the pull's diagonal
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_PROBLEM_H_
