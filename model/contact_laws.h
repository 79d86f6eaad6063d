// Soft-finger contact laws, as pure functions (units: m, N, s, rad).
//
// Normal force (Hertz, with Hunt–Crossley damping):
//   F_n = k·δ^{3/2}·(1 + c·δ̇),  k = (4/3)·E*·√R,   F_n ≥ 0
// Contact patch radius, a ∝ F_n^γ (γ = 1/3 is Hertz; soft-finger models use
// 0 ≤ γ ≤ 1/3), normalised so that γ = 1/3 is exactly Hertz, a = √(R·δ):
//   a = a₁·F_n^γ,  a₁ = (3R / (4E*))^{1/3}  (the Hertz radius at 1 N)
// Torsional friction capacity of a Hertzian pressure distribution:
//   M_max = (3π/16)·μ·a·F_n
// LuGre friction (Canudas de Wit et al. 1995) with bristle state z:
//   ż = v − σ0·|v|·z / g(v),   F = σ0·z + σ1·ż + σ2·v
//   g(v) = F_c + (F_s − F_c)·exp(−(v/v_s)²)       (Stribeck)
// with F_c = μ·F_n and F_s = μ_s·F_n for sliding, and the same law in
// torque units (M_max, μ_s/μ·M_max) for the patch's torsional slip.
#ifndef T2M_MODEL_CONTACT_LAWS_H_
#define T2M_MODEL_CONTACT_LAWS_H_

#include "common/fingertip.h"

namespace t2m::model {

struct HertzParams {
  double modulus = 2.0e5;  // E*, Pa (silicone-like fingertip skin)
  double radius = common::kFingertipRadius;  // R, m (fingertip pad)
  double damping = 0.5;                      // c, s/m (Hunt–Crossley)
  double patch_exponent = 1.0 / 3.0;         // γ in a ∝ F_n^γ
};

struct LuGreParams {
  double sigma0 = 1.0e4;            // bristle stiffness, 1/m (per newton of g)
  double sigma1 = 30.0;             // bristle damping, s/m (per newton of g)
  double sigma2 = 0.05;             // viscous coefficient, N·s/m
  double mu = 1.0;                  // Coulomb coefficient
  double mu_static = 1.3;           // static coefficient (≥ mu)
  double stribeck_velocity = 0.01;  // v_s, m/s (rad/s for torsion)
};

double HertzStiffness(const HertzParams& p);  // k, N/m^{3/2}
double HertzNormalForce(const HertzParams& p, double depth, double depth_rate);
double PatchRadius(const HertzParams& p, double normal_force);
double TorsionalCapacity(double mu, double patch_radius, double normal_force);

// g(v) for a Coulomb level fc and a static level fs (same units).
double StribeckLimit(double fc, double fs, double stribeck_velocity, double v);

// The LuGre bristle with stiffness and damping scaled by the load so that
// the steady sliding force is g(v) + σ2·v whatever the normal force:
// σ0·g and σ1·g are the physical stiffness and damping (N/m, N·s/m).
struct LuGreElement {
  double g = 0;                     // Stribeck limit at the current slip rate
  double sigma0 = 0;                // N/m (σ0 · load)
  double sigma1 = 0;                // N·s/m
  double sigma2 = 0;                // N·s/m
  double v = 0;                     // slip rate
  double Rate(double z) const;      // ż
  double RateJacobian() const;      // ∂ż/∂z = −σ0|v|/g
  double Force(double z) const;     // σ0 z + σ1 ż + σ2 v
  double SteadyDeflection() const;  // z where ż = 0
};

LuGreElement MakeLuGre(const LuGreParams& p, double coulomb_level,
                       double slip_rate);

}  // namespace t2m::model

#endif  // T2M_MODEL_CONTACT_LAWS_H_
