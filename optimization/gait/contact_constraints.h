// The contact constraints of one finger at one knot.
//   HoldConstraint (3 rows): the capsule centre sits on the rim contact
//     point fixed in the lid frame since the hold began (no slip):
//     c = p(q_k) − R(θ_k)·P(φ_f − θ_start) = 0, and at the hold height.
//   SwingConstraint (1 row): the capsule centre clears the lid by at least
//     r_tip + the swing clearance.
// Both give their exact second derivatives for Ipopt's exact Hessian.
#ifndef T2M_OPTIMIZATION_GAIT_CONTACT_CONSTRAINTS_H_
#define T2M_OPTIMIZATION_GAIT_CONTACT_CONSTRAINTS_H_

#include <vector>

#include "optimization/gait/gait_constraint.h"

namespace t2m::optimization {

class HoldConstraint : public GaitConstraint {
 public:
  HoldConstraint(const GaitContext& context, int knot, int finger);
  int num_rows() const override { return 3; }
  void Sparsity(std::vector<int>& rows,
                std::vector<int>& columns) const override;
  void Bounds(double* lower, double* upper) const override;
  void Values(const double* x, const KnotKinematics& kinematics,
              double* g) const override;
  void JacobianValues(const double* x, const KnotKinematics& kinematics,
                      double* values) const override;
  // [finger joints at the knot, θ_k, θ_start (if another knot), Δ (wraps)]
  std::vector<int> HessianVariables() const override;
  void AddHessian(const double* x, const KnotKinematics& kinematics,
                  const double* lambda, double* dense) const override;

 private:
  const GaitContext& context_;
  int knot_, finger_;
  int start_;   // knot the hold began at
  bool wraps_;  // the hold began in the previous cycle
};

class SwingConstraint : public GaitConstraint {
 public:
  SwingConstraint(const GaitContext& context, int knot, int finger);
  int num_rows() const override { return 1; }
  void Sparsity(std::vector<int>& rows,
                std::vector<int>& columns) const override;
  void Bounds(double* lower, double* upper) const override;
  void Values(const double* x, const KnotKinematics& kinematics,
              double* g) const override;
  void JacobianValues(const double* x, const KnotKinematics& kinematics,
                      double* values) const override;
  // [finger joints at the knot, θ_k]
  std::vector<int> HessianVariables() const override;
  void AddHessian(const double* x, const KnotKinematics& kinematics,
                  const double* lambda, double* dense) const override;

 private:
  const GaitContext& context_;
  int knot_, finger_;
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_GAIT_CONTACT_CONSTRAINTS_H_
