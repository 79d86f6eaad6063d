#include "sim/scene/lid_profile.h"
#include "common/math_constants.h"

#include <algorithm>
#include <cmath>

namespace t2m::sim {
namespace {
using common::kPi;
}

LidProfile::LidProfile(LidShape shape, double radius)
    : sides_(SpecOf(shape).sides), radius_(radius) {}

double LidProfile::Perimeter() const {
  if (sides_ == 0) return 2 * kPi * radius_;
  return 2.0 * sides_ * radius_ * std::tan(kPi / sides_);
}

std::vector<std::array<double, 2>> LidProfile::Corners() const {
  std::vector<std::array<double, 2>> corners;
  if (sides_ == 0) return corners;
  // Sides are centred on the polar angles 2πi/n, so the first side faces +x.
  const double circum = radius_ / std::cos(kPi / sides_);
  for (int i = 0; i < sides_; ++i) {
    const double a = (2 * i - 1) * kPi / sides_;
    corners.push_back({circum * std::cos(a), circum * std::sin(a)});
  }
  return corners;
}

RimPoint LidProfile::PointAtArc(double s) const {
  const double perimeter = Perimeter();
  s = std::fmod(s, perimeter);
  if (s < 0) s += perimeter;
  if (sides_ == 0) {
    const double a = s / radius_;
    const double c = std::cos(a), n = std::sin(a);
    return {{radius_ * c, radius_ * n}, {c, n}, {-n, c}};
  }
  // Arc length 0 is the middle of the side facing +x.
  const double side = perimeter / sides_;
  const double shifted = s + side / 2;
  const int side_index = static_cast<int>(shifted / side);
  const double along = shifted - side_index * side - side / 2;  // from middle
  const int i = side_index % sides_;
  const double a = 2 * kPi * i / sides_;
  const double c = std::cos(a), n = std::sin(a);
  return {{radius_ * c - along * n, radius_ * n + along * c}, {c, n}, {-n, c}};
}

RimPoint LidProfile::PointAtAngle(double angle) const {
  const double c = std::cos(angle), n = std::sin(angle);
  if (sides_ == 0) return {{radius_ * c, radius_ * n}, {c, n}, {-n, c}};
  const double sector = 2 * kPi / sides_;
  // Nearest side normal to the ray direction.
  const double i = std::round(angle / sector);
  const double a = i * sector;
  const double nc = std::cos(a), ns = std::sin(a);
  const double t = radius_ / std::max(1e-12, c * nc + n * ns);
  return {{t * c, t * n}, {nc, ns}, {-ns, nc}};
}

double LidProfile::SignedDistance(double x, double y) const {
  if (sides_ == 0) return std::hypot(x, y) - radius_;
  // Regular polygon: fold the point into one sector, then measure to the side
  // segment (exact outside near corners, exact inside).
  const double sector = 2 * kPi / sides_;
  double a = std::atan2(y, x);
  const double r = std::hypot(x, y);
  a -= sector * std::round(a / sector);
  const double px = r * std::cos(a), py = std::abs(r * std::sin(a));
  const double half = radius_ * std::tan(kPi / sides_);
  const double dx = px - radius_;
  // In the folded sector py <= px·tan(π/n), so py > half implies the point is
  // outside, beyond the corner: measure to the corner.
  if (py <= half) return dx;
  return std::hypot(dx, py - half);
}

}  // namespace t2m::sim
