// The speed limits between knot k and the next one (cyclic: the knot after
// the last is knot 0 of the next cycle, the lid advanced by Δ).
//   JointRateConstraint (22 rows): q_{k+1} − q_k within ±v_max·dt.
//   LidRateConstraint (1 row): θ_{k+1} − θ_k within ±ω_max·dt.
//   HorizonRotationConstraint (1 row, receding horizons only, which have no
//   pair across the end): Δ = θ_{K−1} − θ_0, the rotation the objective
//   rewards.
#ifndef T2M_OPTIMIZATION_GAIT_RATE_CONSTRAINTS_H_
#define T2M_OPTIMIZATION_GAIT_RATE_CONSTRAINTS_H_

#include <vector>

#include "optimization/gait/gait_constraint.h"

namespace t2m::optimization {

class JointRateConstraint : public GaitConstraint {
 public:
  JointRateConstraint(const GaitContext& context, int knot);
  int num_rows() const override { return GaitLayout::kJoints; }
  void Sparsity(std::vector<int>& rows,
                std::vector<int>& columns) const override;
  void Bounds(double* lower, double* upper) const override;
  void Values(const double* x, const KnotKinematics& kinematics,
              double* g) const override;
  void JacobianValues(const double* x, const KnotKinematics& kinematics,
                      double* values) const override;

 private:
  const GaitContext& context_;
  int knot_, next_;
};

class LidRateConstraint : public GaitConstraint {
 public:
  LidRateConstraint(const GaitContext& context, int knot);
  int num_rows() const override { return 1; }
  void Sparsity(std::vector<int>& rows,
                std::vector<int>& columns) const override;
  void Bounds(double* lower, double* upper) const override;
  void Values(const double* x, const KnotKinematics& kinematics,
              double* g) const override;
  void JacobianValues(const double* x, const KnotKinematics& kinematics,
                      double* values) const override;

 private:
  const GaitContext& context_;
  int knot_, next_;
};

class HorizonRotationConstraint : public GaitConstraint {
 public:
  explicit HorizonRotationConstraint(const GaitContext& context)
      : context_(context) {}
  int num_rows() const override { return 1; }
  void Sparsity(std::vector<int>& rows,
                std::vector<int>& columns) const override;
  void Bounds(double* lower, double* upper) const override;
  void Values(const double* x, const KnotKinematics& kinematics,
              double* g) const override;
  void JacobianValues(const double* x, const KnotKinematics& kinematics,
                      double* values) const override;

 private:
  const GaitContext& context_;
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_RATE_CONSTRAINTS_H_
