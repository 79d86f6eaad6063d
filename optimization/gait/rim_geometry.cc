#include "optimization/gait/rim_geometry.h"
#include "common/math_constants.h"

#include <cmath>

namespace t2m::optimization {
namespace {
using common::kPi;
}

RimContact RimContactAt(const sim::LidProfile& profile, double psi,
                        double offset) {
  const sim::RimPoint rim = profile.PointAtAngle(psi);
  const Vec2 u = {std::cos(psi), std::sin(psi)};
  const Vec2 u_perp = {-u[1], u[0]};
  RimContact out;
  out.point = {rim.position[0] + offset * rim.normal[0],
               rim.position[1] + offset * rim.normal[1]};
  if (profile.num_sides() == 0) {
    // Circle: p = (r + offset)·u(ψ).
    const double rho = profile.radius() + offset;
    out.dpoint = {rho * u_perp[0], rho * u_perp[1]};
    out.ddpoint = {-rho * u[0], -rho * u[1]};
    return out;
  }
  // Polygon side with normal angle α: p = ρ(ψ)·u(ψ), ρ = r / cos(ψ − α), so
  // dp/dψ = ρ·(tan(ψ − α)·u + u⊥); the offset along the constant normal adds
  // nothing.
  const double alpha = std::atan2(rim.normal[1], rim.normal[0]);
  const double rho = std::hypot(rim.position[0], rim.position[1]);
  const double t = std::tan(psi - alpha);
  out.dpoint = {rho * (t * u[0] + u_perp[0]), rho * (t * u[1] + u_perp[1])};
  // ρ' = ρ·t, t' = 1 + t², u' = u⊥, u⊥' = −u: d²p/dψ² = 2ρt·(t·u + u⊥).
  out.ddpoint = {2 * t * out.dpoint[0], 2 * t * out.dpoint[1]};
  return out;
}

Vec2 Rotate(double angle, const Vec2& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}

Vec2 RotateDerivative(double angle, const Vec2& v) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {-s * v[0] - c * v[1], c * v[0] - s * v[1]};
}

double SupportDistance(const sim::LidProfile& profile, const Vec2& p,
                       Vec2* gradient) {
  const int n = profile.num_sides();
  if (n == 0) {
    const double norm = std::max(1e-12, std::hypot(p[0], p[1]));
    if (gradient) *gradient = {p[0] / norm, p[1] / norm};
    return norm - profile.radius();
  }
  double best = -1e300;
  Vec2 best_normal{};
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;  // sides face the polar angles 2πi/n
    const Vec2 normal = {std::cos(a), std::sin(a)};
    const double d = normal[0] * p[0] + normal[1] * p[1] - profile.radius();
    if (d > best) best = d, best_normal = normal;
  }
  if (gradient) *gradient = best_normal;
  return best;
}

std::array<double, 4> SupportDistanceHessian(const sim::LidProfile& profile,
                                             const Vec2& p) {
  if (profile.num_sides() != 0) return {0, 0, 0, 0};
  const double norm = std::max(1e-12, std::hypot(p[0], p[1]));
  const double ux = p[0] / norm, uy = p[1] / norm;
  return {(1 - ux * ux) / norm, -ux * uy / norm, -ux * uy / norm,
          (1 - uy * uy) / norm};
}

}  // namespace t2m::optimization
