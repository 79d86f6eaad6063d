#include "optimization/contact_constraints.h"

#include "common/fingertip.h"
#include "optimization/rim_geometry.h"
#include "sim/kinematics/grasp_residual.h"

namespace t2m::optimization {
HoldConstraint::HoldConstraint(const GaitContext& context, int knot, int finger)
    : context_(context),
      knot_(knot),
      finger_(finger),
      start_(context.schedule->hold_start[knot][finger]),
      wraps_(context.schedule->hold_wraps[knot][finger]) {}

void HoldConstraint::Sparsity(std::vector<int>& rows,
                              std::vector<int>& columns) const {
  const GaitLayout& l = context_.layout;
  for (int a = 0; a < 3; ++a) {
    auto add = [&](int column) {
      rows.push_back(a);
      columns.push_back(column);
    };
    for (int j : sim::FingerJoints(static_cast<sim::Finger>(finger_)))
      add(l.QIndex(knot_, j));
    add(l.ThetaIndex(knot_));
    if (start_ != knot_) add(l.ThetaIndex(start_));
    if (wraps_) add(l.DeltaIndex());
  }
}

void HoldConstraint::Bounds(double* lower, double* upper) const {
  for (int a = 0; a < 3; ++a) lower[a] = upper[a] = 0;
}

void HoldConstraint::Values(const double* x, const KnotKinematics& kinematics,
                            double* g) const {
  const double* p = kinematics.TipPosition(knot_, finger_);
  const double offset = common::kFingertipRadius + context_.params->squeeze;
  const double psi = context_.contact_angles[finger_] -
                     context_.HoldStartAngle(x, knot_, finger_);
  const Vec2 target =
      Rotate(x[context_.layout.ThetaIndex(knot_)],
             RimContactAt(*context_.profile, psi, offset).point);
  g[0] = p[0] - target[0];
  g[1] = p[1] - target[1];
  g[2] = p[2] - context_.contact_z;
}

void HoldConstraint::JacobianValues(const double* x,
                                    const KnotKinematics& kinematics,
                                    double* values) const {
  const double* jac = kinematics.TipJacobian(knot_, finger_);
  const int joints = static_cast<int>(kinematics.FingerJoints(finger_).size());
  const double offset = common::kFingertipRadius + context_.params->squeeze;
  const double theta = x[context_.layout.ThetaIndex(knot_)];
  const RimContact rim =
      RimContactAt(*context_.profile,
                   context_.contact_angles[finger_] -
                       context_.HoldStartAngle(x, knot_, finger_),
                   offset);
  // c = p − R(θ_k)·P(φ − α_s): ∂c/∂θ_k = −R'P, ∂c/∂α_s = +R·P'.
  const Vec2 d_theta = RotateDerivative(theta, rim.point);
  const Vec2 d_start = Rotate(theta, rim.dpoint);
  int e = 0;
  for (int a = 0; a < 3; ++a) {
    for (int c = 0; c < joints; ++c)
      values[e++] = jac[a * KnotKinematics::kMaxFingerJoints + c];
    const double dk = a == 2 ? 0 : -d_theta[a];
    const double ds = a == 2 ? 0 : d_start[a];
    if (start_ == knot_) {
      values[e++] = dk + ds;
    } else {
      values[e++] = dk;
      values[e++] = ds;
    }
    if (wraps_) values[e++] = -ds;  // α_s = θ_s − Δ
  }
}

SwingConstraint::SwingConstraint(const GaitContext& context, int knot,
                                 int finger)
    : context_(context), knot_(knot), finger_(finger) {}

void SwingConstraint::Sparsity(std::vector<int>& rows,
                               std::vector<int>& columns) const {
  for (int j : sim::FingerJoints(static_cast<sim::Finger>(finger_))) {
    rows.push_back(0);
    columns.push_back(context_.layout.QIndex(knot_, j));
  }
  rows.push_back(0);
  columns.push_back(context_.layout.ThetaIndex(knot_));
}

void SwingConstraint::Bounds(double* lower, double* upper) const {
  lower[0] =
      common::kFingertipRadius +
      RequiredClearance(*context_.schedule, *context_.params, knot_, finger_);
  upper[0] = 1e19;  // Ipopt's "no bound"
}

void SwingConstraint::Values(const double* x, const KnotKinematics& kinematics,
                             double* g) const {
  const double* p = kinematics.TipPosition(knot_, finger_);
  g[0] = SupportDistance(
      *context_.profile,
      Rotate(-x[context_.layout.ThetaIndex(knot_)], {p[0], p[1]}));
}

void SwingConstraint::JacobianValues(const double* x,
                                     const KnotKinematics& kinematics,
                                     double* values) const {
  const double* p = kinematics.TipPosition(knot_, finger_);
  const double* jac = kinematics.TipJacobian(knot_, finger_);
  const int joints = static_cast<int>(kinematics.FingerJoints(finger_).size());
  const double theta = x[context_.layout.ThetaIndex(knot_)];
  Vec2 grad;
  SupportDistance(*context_.profile, Rotate(-theta, {p[0], p[1]}), &grad);
  // g = D(R(−θ)·p): ∂g/∂q = ∇D·R(−θ)·J, ∂g/∂θ = −∇D·R'(−θ)·p.
  int e = 0;
  for (int c = 0; c < joints; ++c) {
    const Vec2 column =
        Rotate(-theta, {jac[c], jac[KnotKinematics::kMaxFingerJoints + c]});
    values[e++] = grad[0] * column[0] + grad[1] * column[1];
  }
  const Vec2 d = RotateDerivative(-theta, {p[0], p[1]});
  values[e++] = -(grad[0] * d[0] + grad[1] * d[1]);
}

}  // namespace t2m::optimization
