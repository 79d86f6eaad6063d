#include "optimization/gait/rate_constraints.h"

#include "sim/scene/shadow_hand_spec.h"

namespace t2m::optimization {

JointRateConstraint::JointRateConstraint(const GaitContext& context, int knot)
    : context_(context),
      knot_(knot),
      next_((knot + 1) % context.layout.knots) {}

void JointRateConstraint::Sparsity(std::vector<int>& rows,
                                   std::vector<int>& columns) const {
  const GaitLayout& l = context_.layout;
  for (int j = 0; j < GaitLayout::kJoints; ++j) {
    rows.insert(rows.end(), {j, j});
    columns.insert(columns.end(), {l.QIndex(next_, j), l.QIndex(knot_, j)});
  }
}

void JointRateConstraint::Bounds(double* lower, double* upper) const {
  for (int j = 0; j < GaitLayout::kJoints; ++j) {
    upper[j] = JointStepBound(*context_.params, j);
    lower[j] = -upper[j];
  }
}

void JointRateConstraint::Values(const double* x, const KnotKinematics&,
                                 double* g) const {
  const GaitLayout& l = context_.layout;
  for (int j = 0; j < GaitLayout::kJoints; ++j)
    g[j] = x[l.QIndex(next_, j)] - x[l.QIndex(knot_, j)];
}

void JointRateConstraint::JacobianValues(const double*, const KnotKinematics&,
                                         double* values) const {
  for (int j = 0; j < GaitLayout::kJoints; ++j) {
    values[2 * j] = 1;
    values[2 * j + 1] = -1;
  }
}

LidRateConstraint::LidRateConstraint(const GaitContext& context, int knot)
    : context_(context),
      knot_(knot),
      next_((knot + 1) % context.layout.knots) {}

void LidRateConstraint::Sparsity(std::vector<int>& rows,
                                 std::vector<int>& columns) const {
  const GaitLayout& l = context_.layout;
  rows.insert(rows.end(), {0, 0});
  columns.insert(columns.end(), {l.ThetaIndex(next_), l.ThetaIndex(knot_)});
  if (next_ == 0) {  // across the cycle boundary: θ_K = θ_0 + Δ
    rows.push_back(0);
    columns.push_back(l.DeltaIndex());
  }
}

void LidRateConstraint::Bounds(double* lower, double* upper) const {
  const GaitNlpParams& p = *context_.params;
  const double dt = p.period / context_.layout.knots;
  upper[0] = p.max_lid_velocity * dt;
  lower[0] = -upper[0];
}

void LidRateConstraint::Values(const double* x, const KnotKinematics&,
                               double* g) const {
  const GaitLayout& l = context_.layout;
  g[0] = x[l.ThetaIndex(next_)] + (next_ == 0 ? x[l.DeltaIndex()] : 0) -
         x[l.ThetaIndex(knot_)];
}

void LidRateConstraint::JacobianValues(const double*, const KnotKinematics&,
                                       double* values) const {
  values[0] = 1;
  values[1] = -1;
  if (next_ == 0) values[2] = 1;
}

void HorizonRotationConstraint::Sparsity(std::vector<int>& rows,
                                         std::vector<int>& columns) const {
  const GaitLayout& l = context_.layout;
  rows.insert(rows.end(), {0, 0, 0});
  columns.insert(columns.end(),
                 {l.DeltaIndex(), l.ThetaIndex(l.knots - 1), l.ThetaIndex(0)});
}

void HorizonRotationConstraint::Bounds(double* lower, double* upper) const {
  lower[0] = upper[0] = 0;
}

void HorizonRotationConstraint::Values(const double* x, const KnotKinematics&,
                                       double* g) const {
  const GaitLayout& l = context_.layout;
  g[0] = x[l.DeltaIndex()] - x[l.ThetaIndex(l.knots - 1)] + x[l.ThetaIndex(0)];
}

void HorizonRotationConstraint::JacobianValues(const double*,
                                               const KnotKinematics&,
                                               double* values) const {
  values[0] = 1;
  values[1] = -1;
  values[2] = 1;
}

}  // namespace t2m::optimization
