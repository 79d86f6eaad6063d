// The finger-gaiting NLP's mathematics, independent of any solver: the
// variables (GaitLayout), the objective, and the constraints, assembled from
// one block per contact (HoldConstraint / SwingConstraint per finger and
// knot) and per knot pair (JointRateConstraint, LidRateConstraint), with
// the exact sparse Jacobian (MuJoCo site Jacobians for the hand, closed
// forms for the rim). The Ipopt adapter (gait_nlp.cc) and the
// finite-difference test both use it.
#ifndef T2M_OPTIMIZATION_GAIT_GAIT_PROBLEM_H_
#define T2M_OPTIMIZATION_GAIT_GAIT_PROBLEM_H_

#include <memory>
#include <vector>

#include "optimization/gait/gait_constraint.h"
#include "optimization/gait/gait_params.h"
#include "optimization/gait/gait_trajectory.h"
#include "sim/scene/scene.h"

namespace t2m::optimization {

// Which K knots the problem spans: the cycle (periodic: q_K = q_0, θ_K =
// θ_0 + Δ, the open-loop gait and the cycle MPC), or a receding horizon
// that starts at cycle knot `phase` and does not close (Δ = θ_{K−1} − θ_0,
// first and second differences only inside the horizon, knot 0 within one
// knot's joint travel of the command in effect, a terminal pull instead of
// the closure).
struct GaitHorizon {
  bool receding = false;
  int phase = 0;  // receding: cycle knot of horizon knot 0, in [0, K)
};

class GaitProblem {
 public:
  // Receding horizons: θ_0 may differ from the measured lid angle by up to
  // this (rad), at this cost per rad² (1000: the rotation reward moves it
  // by 0.5 mrad).
  static constexpr double kStartLidGive = 0.1, kStartLidWeight = 1000;

  GaitProblem(const sim::Scene& scene, const GaitSchedule& gait,
              const GaitNlpParams& params, const GaitHorizon& horizon = {});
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
  // Receding horizons: weight·|q_{K−1} − pose|² (per rad²) in the objective,
  // e.g. the cycle's pose at that phase, so that the horizon ends where
  // the gait can go on. nullptr: none.
  void SetTerminal(const sim::JointValues* pose, double weight);
  const GaitHorizon& horizon() const { return horizon_; }

  // The constraint blocks in their fixed order (a shifted warm start maps
  // multipliers block by block): contact (knot, finger), then joint and
  // lid rate per knot pair, then (receding) the horizon's rotation.
  int num_blocks() const { return static_cast<int>(blocks_.size()); }
  int ContactBlock(int knot, int finger) const {
    return knot * sim::kNumFingers + finger;
  }
  int JointRateBlock(int pair) const {
    return context_.layout.knots * sim::kNumFingers + 2 * pair;
  }
  int LidRateBlock(int pair) const { return JointRateBlock(pair) + 1; }
  int num_rate_pairs() const {
    return horizon_.receding ? context_.layout.knots - 1
                             : context_.layout.knots;
  }
  int BlockFirstRow(int block) const { return blocks_[block].first_row; }
  int BlockRows(int block) const {
    return blocks_[block].constraint->num_rows();
  }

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
  double StartLidWeight() const {
    return horizon_.receding ? kStartLidWeight : 0.0;
  }
  // One constraint block and where its rows and Jacobian entries start.
  struct Block {
    std::unique_ptr<GaitConstraint> constraint;
    int first_row = 0, first_nonzero = 0;
  };
  void AddBlock(std::unique_ptr<GaitConstraint> constraint);
  void BuildHessianStructure();
  // Whether the first difference q_{k+1} − q_k and the second difference
  // about knot k are in the objective (all of them on a cycle).
  bool HasFirstDifference(int k) const {
    return !horizon_.receding || k + 1 < context_.layout.knots;
  }
  bool HasSecondDifference(int k) const {
    return !horizon_.receding || (k > 0 && k + 1 < context_.layout.knots);
  }

  const sim::Scene& scene_;
  GaitNlpParams params_;
  GaitHorizon horizon_;
  GaitSchedule gait_;
  KnotSchedule schedule_;
  GaitContext context_;
  KnotKinematics kinematics_;
  std::vector<Block> blocks_;
  int num_rows_ = 0;
  double start_angle_ = 0, hand_weight_ = 0;
  sim::JointValues start_hand_{};
  bool has_start_hand_ = false;
  double terminal_weight_ = 0;
  sim::JointValues terminal_pose_{};
  std::vector<int> jac_rows_, jac_cols_;
  std::vector<int> hess_rows_, hess_cols_;
  // The objective's constant Hessian as (entry, value); per block, the entry
  // of each local (i, j) of its dense Hessian, −1 above the diagonal.
  std::vector<std::pair<int, double>> objective_hessian_;
  std::vector<std::vector<int>> block_hessian_entries_;
  std::array<int, kJoints> hand_hessian_entries_{};      // the pull's diagonal
  std::array<int, kJoints> terminal_hessian_entries_{};  // q_{K−1}'s diagonal
  int start_lid_hessian_entry_ = 0;                      // θ_0's diagonal
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_GAIT_PROBLEM_H_
