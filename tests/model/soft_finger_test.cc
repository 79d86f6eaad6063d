// Soft-finger contact laws and their CVODE integration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/math_constants.h"
#include "model/contact_laws.h"
#include "model/soft_finger_model.h"

namespace t2m::model {
namespace {

TEST(ContactLaws, HertzForceAndPatchRadiusMatchClosedForms) {
  HertzParams p;
  p.damping = 0;
  const double k = 4.0 / 3.0 * p.modulus * std::sqrt(p.radius);
  for (double depth : {1e-4, 5e-4, 2e-3}) {
    const double f = HertzNormalForce(p, depth, 0);
    EXPECT_NEAR(f, k * std::pow(depth, 1.5), 1e-12 * f);
    // γ = 1/3 is Hertz: a = √(R·δ).
    EXPECT_NEAR(PatchRadius(p, f), std::sqrt(p.radius * depth), 1e-12);
    EXPECT_NEAR(TorsionalCapacity(0.8, 0.004, f),
                3 * common::kPi / 16 * 0.8 * 0.004 * f, 1e-15);
  }
  EXPECT_EQ(HertzNormalForce(p, -1e-3, 0), 0.0);
  p.damping = 0.5;  // Hunt–Crossley: pressing in adds force, pulling out less
  EXPECT_GT(HertzNormalForce(p, 1e-3, 0.1), HertzNormalForce(p, 1e-3, 0));
  EXPECT_LT(HertzNormalForce(p, 1e-3, -0.1), HertzNormalForce(p, 1e-3, 0));
  p.patch_exponent = 0;  // γ = 0: constant patch
  EXPECT_NEAR(PatchRadius(p, 0.1), PatchRadius(p, 10.0), 1e-15);
}

TEST(ContactLaws, StribeckCurveHasTheRightShape) {
  const double fc = 1.0, fs = 1.3, vs = 0.01;
  EXPECT_DOUBLE_EQ(StribeckLimit(fc, fs, vs, 0), fs);
  EXPECT_NEAR(StribeckLimit(fc, fs, vs, 1.0), fc, 1e-12);
  double previous = fs;
  for (double v = 0.001; v < 0.1; v += 0.001) {
    const double g = StribeckLimit(fc, fs, vs, v);
    EXPECT_LE(g, previous);
    EXPECT_GE(g, fc);
    EXPECT_DOUBLE_EQ(g, StribeckLimit(fc, fs, vs, -v));  // symmetric
    previous = g;
  }
}

FingerContactInput Sliding(double depth, double v) {
  FingerContactInput in;
  in.depth = depth;
  in.slip_velocity = v;
  in.lever_arm = 0.04;
  return in;
}

TEST(SoftFingerModel, SteadySlidingGivesCoulombPlusViscous) {
  SoftFingerModel model(1);
  const double v = 0.2;  // ≫ v_s: Stribeck term negligible
  double torque = 0;
  for (int i = 0; i < 20; ++i)
    torque = model.Step({Sliding(1e-3, v)}, 1.0 / 120);
  const auto& c = model.contacts()[0];
  const auto& p = model.params().tangential;
  const double expected = p.mu * c.normal_force + p.sigma2 * v;
  EXPECT_NEAR(c.tangential_force, expected, 1e-4 * expected);
  EXPECT_NEAR(torque, 0.04 * expected, 1e-4 * 0.04 * expected);
  EXPECT_TRUE(c.sliding);
  // Reversing the slip reverses the force.
  for (int i = 0; i < 20; ++i) model.Step({Sliding(1e-3, -v)}, 1.0 / 120);
  EXPECT_NEAR(model.contacts()[0].tangential_force, -expected, 1e-4 * expected);
}

TEST(SoftFingerModel, StuckContactKeepsTheBristleBounded) {
  SoftFingerModel model(1);
  const auto& p = model.params().tangential;
  // Creeping micro-slip back and forth: the bristle never exceeds g_max/σ0.
  double bound = 0;
  for (int i = 0; i < 400; ++i) {
    const double v = 0.002 * std::sin(0.05 * i);
    model.Step({Sliding(1e-3, v)}, 1.0 / 120);
    const auto& c = model.contacts()[0];
    bound = (p.mu_static * c.normal_force) / (p.sigma0 * p.mu * c.normal_force);
    ASSERT_LE(std::abs(c.bristle), bound * (1 + 1e-6)) << i;
  }
  EXPECT_GT(bound, 0);
  // At rest (v = 0) the state holds.
  const double z = model.contacts()[0].bristle;
  model.Step({Sliding(1e-3, 0)}, 1.0);
  EXPECT_NEAR(model.contacts()[0].bristle, z, 1e-12);
}

TEST(SoftFingerModel, AnalyticJacobianMatchesFiniteDifferences) {
  SoftFingerModel model(3);
  std::vector<FingerContactInput> in = {
      Sliding(1e-3, 0.05), Sliding(5e-4, -0.02), Sliding(2e-3, 0.3)};
  in[1].spin_velocity = 0.4;
  in[2].spin_velocity = -1.2;
  model.SetInputs(in);
  const int n = 6;
  std::vector<double> z = {1e-5, -2e-5, 3e-5, 1e-4, -4e-6, 2e-4}, jac(n * n),
                      f0(n), f1(n);
  model.Jacobian(z.data(), jac.data());
  for (int c = 0; c < n; ++c) {
    const double h = 1e-9;
    std::vector<double> zp = z, zm = z;
    zp[c] += h;
    zm[c] -= h;
    model.Rhs(zp.data(), f1.data());
    model.Rhs(zm.data(), f0.data());
    for (int r = 0; r < n; ++r) {
      const double fd = (f1[r] - f0[r]) / (2 * h);
      EXPECT_NEAR(jac[r * n + c], fd, 1e-6 * (1 + std::abs(fd)))
          << r << "," << c;
    }
  }
}

// With inputs held over a step the bristle ODE is linear:
// z(t) = z_ss + (z0 − z_ss)·exp(−λt), λ = σ0|v|/g.
TEST(SoftFingerModel, CvodeAgreesWithTheClosedForm) {
  for (const double rtol : {1e-6, 1e-10}) {
    SoftFingerParams params;
    params.integrator = SoftFingerIntegrator::kCvode;
    params.relative_tolerance = rtol;
    params.absolute_tolerance = rtol * 1e-4;
    SoftFingerModel model(1, params);
    const FingerContactInput in = Sliding(1e-3, 0.01);
    model.Step({in}, 1e-3);  // from z = 0
    model.SetInputs({in});
    const double fn = model.contacts()[0].normal_force;
    const LuGreElement e =
        MakeLuGre(params.tangential, params.tangential.mu * fn, 0.01);
    const double lambda = e.sigma0 * 0.01 / e.g;
    const double zss = e.SteadyDeflection();
    const double expected = zss * (1 - std::exp(-lambda * 1e-3));
    // Stated accuracy: within 100·rtol relative (global error of the BDF run).
    EXPECT_NEAR(model.contacts()[0].bristle, expected,
                100 * rtol * std::abs(expected))
        << "rtol " << rtol;
  }
}

TEST(SoftFingerModel, ExplicitEulerDivergesWhereCvodeStaysStable) {
  SoftFingerParams cvode;
  cvode.integrator = SoftFingerIntegrator::kCvode;
  SoftFingerModel model(1, cvode);
  const FingerContactInput in = Sliding(1e-3, 0.1);
  const double dt = 1.0 / 120;
  model.SetInputs({in});
  double z = 0, rate;
  for (int i = 0; i < 30; ++i) {  // forward Euler at the sim's step
    model.Rhs(&z, &rate);
    z += dt * rate;
  }
  const double zss =
      MakeLuGre(model.params().tangential,
                model.params().tangential.mu * model.contacts()[0].normal_force,
                0.1)
          .SteadyDeflection();
  EXPECT_GT(std::abs(z), 1e3 * std::abs(zss))
      << "explicit Euler should blow up";
  StepReport report;
  for (int i = 0; i < 30; ++i) model.Step({in}, dt, &report);
  EXPECT_TRUE(report.ok);
  EXPECT_NEAR(model.contacts()[0].bristle, zss, 1e-6 * std::abs(zss));
  EXPECT_EQ(model.failures(), 0);
}

// The default path is the exact solution of the same ODE: one step of any
// length lands on the closed form, and it agrees with a tight CVODE run
// step by step over a varying slip history.
TEST(SoftFingerModel, TheExactPathIsTheClosedFormAndMatchesTightCvode) {
  SoftFingerModel exact(1);
  ASSERT_EQ(exact.params().integrator, SoftFingerIntegrator::kExact);
  const FingerContactInput in = Sliding(1e-3, 0.01);
  exact.Step({in}, 1e-3);
  const double fn = exact.contacts()[0].normal_force;
  const LuGreElement e = MakeLuGre(exact.params().tangential,
                                   exact.params().tangential.mu * fn, 0.01);
  const double lambda = e.sigma0 * 0.01 / e.g;
  EXPECT_NEAR(exact.contacts()[0].bristle,
              e.SteadyDeflection() * (1 - std::exp(-lambda * 1e-3)), 1e-15);
  SoftFingerParams tight;
  tight.integrator = SoftFingerIntegrator::kCvode;
  tight.relative_tolerance = 1e-10;
  tight.absolute_tolerance = 1e-14;
  SoftFingerModel fast(2), reference(2, tight);
  double worst = 0, scale = 0;
  for (int i = 0; i < 600; ++i) {
    const double t = i / 120.0;
    const std::vector<FingerContactInput> inputs = {
        Sliding(1e-3 * (1 + 0.5 * std::sin(t)), 0.02 * std::sin(3 * t)),
        Sliding(i % 100 < 50 ? 8e-4 : 0, 0.005 * std::cos(7 * t))};
    const double a = fast.Step(inputs, 1.0 / 120);
    const double b = reference.Step(inputs, 1.0 / 120);
    worst = std::max(worst, std::abs(a - b));
    scale = std::max(scale, std::abs(b));
  }
  EXPECT_GT(scale, 1e-3);
  EXPECT_LT(worst, 1e-6 * scale) << "max torque difference " << worst;
}

TEST(SoftFingerModel, BadInputIsAClearError) {
  SoftFingerModel model(2);
  EXPECT_THROW(model.Step({Sliding(1e-3, 0.1)}, 0.01), std::invalid_argument);
  // A NaN input is a counted failure with a reset, not a crash.
  FingerContactInput nan = Sliding(1e-3, std::nan(""));
  StepReport report;
  const double torque = model.Step({nan, nan}, 0.01, &report);
  EXPECT_FALSE(report.ok);
  EXPECT_EQ(torque, 0.0);
  EXPECT_EQ(model.failures(), 1);
  EXPECT_TRUE(model.Step({Sliding(1e-3, 0.1), Sliding(0, 0)}, 0.01, &report) >
              0);
  EXPECT_TRUE(report.ok);
  SoftFingerParams cvode;
  cvode.integrator = SoftFingerIntegrator::kCvode;
  SoftFingerModel reference(2, cvode);
  EXPECT_EQ(reference.Step({nan, nan}, 0.01, &report), 0.0);
  EXPECT_FALSE(report.ok);
  EXPECT_EQ(reference.failures(), 1);
}

}  // namespace
}  // namespace t2m::model
