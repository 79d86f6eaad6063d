#include "model/contact_laws.h"
#include "common/math_constants.h"

#include <cmath>

namespace t2m::model {

double HertzStiffness(const HertzParams& p) {
  return 4.0 / 3.0 * p.modulus * std::sqrt(p.radius);
}

double HertzNormalForce(const HertzParams& p, double depth, double depth_rate) {
  if (depth <= 0) return 0;
  const double f =
      HertzStiffness(p) * std::pow(depth, 1.5) * (1 + p.damping * depth_rate);
  return f > 0 ? f : 0;
}

double PatchRadius(const HertzParams& p, double normal_force) {
  if (normal_force <= 0) return 0;
  const double a1 = std::cbrt(3 * p.radius / (4 * p.modulus));
  return a1 * std::pow(normal_force, p.patch_exponent);
}

double TorsionalCapacity(double mu, double patch_radius, double normal_force) {
  return 3 * common::kPi / 16 * mu * patch_radius * normal_force;
}

double StribeckLimit(double fc, double fs, double vs, double v) {
  const double r = v / vs;
  return fc + (fs - fc) * std::exp(-r * r);
}

double LuGreElement::Rate(double z) const {
  if (g <= 0) return 0;  // no load, no bristle (the model zeroes z)
  return v - sigma0 * std::abs(v) * z / g;
}

double LuGreElement::RateJacobian() const {
  return g > 0 ? -sigma0 * std::abs(v) / g : 0;
}

double LuGreElement::Force(double z) const {
  if (g <= 0) return 0;
  return sigma0 * z + sigma1 * Rate(z) + sigma2 * v;
}

double LuGreElement::SteadyDeflection() const {
  if (g <= 0 || v == 0) return 0;
  return g / sigma0 * (v > 0 ? 1 : -1);
}

LuGreElement MakeLuGre(const LuGreParams& p, double coulomb_level,
                       double slip_rate) {
  LuGreElement e;
  const double fc = coulomb_level, fs = coulomb_level * p.mu_static / p.mu;
  e.g = StribeckLimit(fc, fs, p.stribeck_velocity, slip_rate);
  // Load-scaled bristles: σ0·F_c N/m; keeps the steady force at g(v).
  e.sigma0 = p.sigma0 * fc;
  e.sigma1 = p.sigma1 * fc;
  e.sigma2 = p.sigma2;
  e.v = slip_rate;
  return e;
}

}  // namespace t2m::model
