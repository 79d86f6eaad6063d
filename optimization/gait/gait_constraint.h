// GaitConstraint, a block of constraint rows of the finger-gaiting NLP that
// owns its bounds, values and Jacobian entries (as in ifopt/towr). It reads
// the variable layout and shared context (gait_layout.h) and the fingertip
// kinematics (knot_kinematics.h); GaitProblem stacks the blocks.
#ifndef T2M_OPTIMIZATION_GAIT_GAIT_CONSTRAINT_H_
#define T2M_OPTIMIZATION_GAIT_GAIT_CONSTRAINT_H_

#include <vector>

#include "optimization/gait/gait_layout.h"
#include "optimization/gait/knot_kinematics.h"

namespace t2m::optimization {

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

#endif  // T2M_OPTIMIZATION_GAIT_GAIT_CONSTRAINT_H_
