#include "optimization/gait/contact_constraints.h"

#include <algorithm>

#include "common/fingertip.h"
#include "optimization/gait/rim_geometry.h"
#include "sim/kinematics/grasp_residual.h"

namespace t2m::optimization {
HoldConstraint::HoldConstraint(const GaitContext& context, int knot, int finger)
    : context_(context),
      knot_(knot),
      finger_(finger),
      start_(context.schedule->hold_start[knot][finger]),
      wraps_(context.schedule->periodic &&
             context.schedule->hold_wraps[knot][finger]) {}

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
  const double psi = context_.HoldPsi(x, knot_, finger_);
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
  const RimContact rim = RimContactAt(
      *context_.profile, context_.HoldPsi(x, knot_, finger_), offset);
  // c = p − R(θ_k)·P(φ − α_s): ∂c/∂θ_k = −R'P, ∂c/∂α_s = +R·P' (0 pinned).
  const bool pinned = context_.IsPinned(knot_, finger_);
  const Vec2 d_theta = RotateDerivative(theta, rim.point);
  const Vec2 d_start = pinned ? Vec2{0, 0} : Rotate(theta, rim.dpoint);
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

std::vector<int> HoldConstraint::HessianVariables() const {
  const GaitLayout& l = context_.layout;
  std::vector<int> v;
  for (int j : sim::FingerJoints(static_cast<sim::Finger>(finger_)))
    v.push_back(l.QIndex(knot_, j));
  v.push_back(l.ThetaIndex(knot_));
  if (start_ != knot_) v.push_back(l.ThetaIndex(start_));
  if (wraps_) v.push_back(l.DeltaIndex());
  return v;
}

void HoldConstraint::AddHessian(const double* x,
                                const KnotKinematics& kinematics,
                                const double* lambda, double* dense) const {
  constexpr int kJ = KnotKinematics::kMaxFingerJoints;
  const int joints = static_cast<int>(kinematics.FingerJoints(finger_).size());
  const int n = static_cast<int>(HessianVariables().size());
  // p(q): Σ_a λ_a ∂²p_a/∂q∂q.
  const double* hess = kinematics.TipHessian(knot_, finger_);
  for (int i = 0; i < joints; ++i)
    for (int j = 0; j < joints; ++j)
      for (int a = 0; a < 3; ++a)
        dense[i * n + j] += lambda[a] * hess[(a * kJ + i) * kJ + j];
  // −T(θ, α) = −R(θ)·P(φ − α) with θ = θ_k, α = θ_start − [wraps]·Δ:
  // T_θθ = −R·P, T_θα = −R'·P', T_αα = R·P''.
  const double offset = common::kFingertipRadius + context_.params->squeeze;
  const double theta = x[context_.layout.ThetaIndex(knot_)];
  const RimContact rim = RimContactAt(
      *context_.profile, context_.HoldPsi(x, knot_, finger_), offset);
  const Vec2 t_tt = Rotate(theta, rim.point),
             t_ta = RotateDerivative(theta, rim.dpoint),
             t_aa = Rotate(theta, rim.ddpoint);
  // How θ and α move with the local variables after the joints.
  std::vector<double> d_theta(n, 0.0), d_alpha(n, 0.0);
  d_theta[joints] = 1;
  if (start_ == knot_) {
    d_alpha[joints] = 1;
  } else {
    d_alpha[joints + 1] = 1;
  }
  if (wraps_) d_alpha[n - 1] = -1;
  if (context_.IsPinned(knot_, finger_))
    std::fill(d_alpha.begin(), d_alpha.end(), 0.0);  // α is a constant
  for (int a = 0; a < 2; ++a) {
    // Second derivatives of −T_a in (θ, α).
    const double h_tt = t_tt[a], h_ta = t_ta[a], h_aa = -t_aa[a];
    for (int i = joints; i < n; ++i)
      for (int j = joints; j < n; ++j)
        dense[i * n + j] +=
            lambda[a] *
            (d_theta[i] * d_theta[j] * h_tt +
             (d_theta[i] * d_alpha[j] + d_alpha[i] * d_theta[j]) * h_ta +
             d_alpha[i] * d_alpha[j] * h_aa);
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

namespace t2m::optimization {

std::vector<int> SwingConstraint::HessianVariables() const {
  std::vector<int> v;
  for (int j : sim::FingerJoints(static_cast<sim::Finger>(finger_)))
    v.push_back(context_.layout.QIndex(knot_, j));
  v.push_back(context_.layout.ThetaIndex(knot_));
  return v;
}

void SwingConstraint::AddHessian(const double* x,
                                 const KnotKinematics& kinematics,
                                 const double* lambda, double* dense) const {
  // g = D(u), u = R(−θ)·p(q): ∇²g = Σ_b ∂D/∂u_b ∇²u_b + ∂uᵀ ∇²D ∂u.
  constexpr int kJ = KnotKinematics::kMaxFingerJoints;
  const int joints = static_cast<int>(kinematics.FingerJoints(finger_).size());
  const int n = joints + 1;
  const double* p = kinematics.TipPosition(knot_, finger_);
  const double* jac = kinematics.TipJacobian(knot_, finger_);
  const double* hess = kinematics.TipHessian(knot_, finger_);
  const double theta = x[context_.layout.ThetaIndex(knot_)];
  const Vec2 u = Rotate(-theta, {p[0], p[1]});
  Vec2 grad;
  SupportDistance(*context_.profile, u, &grad);
  const std::array<double, 4> d2 = SupportDistanceHessian(*context_.profile, u);
  // ∂u/∂v per local variable, and ∂²u/∂v_i∂v_j.
  std::vector<Vec2> du(n);
  for (int c = 0; c < joints; ++c)
    du[c] = Rotate(-theta, {jac[c], jac[kJ + c]});
  du[joints] = RotateDerivative(-theta, {p[0], p[1]});
  du[joints] = {-du[joints][0], -du[joints][1]};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Vec2 ddu;
      if (i < joints && j < joints) {
        ddu = Rotate(
            -theta, {hess[(0 * kJ + i) * kJ + j], hess[(1 * kJ + i) * kJ + j]});
      } else if (i < joints || j < joints) {
        const int c = i < joints ? i : j;  // ∂/∂θ of R(−θ)·J_c
        const Vec2 r = RotateDerivative(-theta, {jac[c], jac[kJ + c]});
        ddu = {-r[0], -r[1]};
      } else {
        ddu = {-u[0], -u[1]};  // d²/dθ² R(−θ)·p = −R(−θ)·p
      }
      const double curvature =
          du[i][0] * (d2[0] * du[j][0] + d2[1] * du[j][1]) +
          du[i][1] * (d2[2] * du[j][0] + d2[3] * du[j][1]);
      dense[i * n + j] +=
          lambda[0] * (grad[0] * ddu[0] + grad[1] * ddu[1] + curvature);
    }
}

}  // namespace t2m::optimization
