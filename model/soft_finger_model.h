// Soft-finger patch contact for the lid's virtual torque (the paper's
// "virtual torque": more normal force at the tactile sensors → more
// friction → more torque in the direction the fingers drive the lid).
//
// For each finger i, held constant over one step dt:
//   inputs  δ_i (penetration, m), δ̇_i (m/s), v_i (tangential slip of the pad
//           along the rim relative to the lid, m/s, + = opening direction),
//           ω_i (spin of the pad about the contact normal relative to the
//           lid, rad/s), r_i (lever arm: distance from the lid axis, m),
//           n_i·z (alignment of the contact normal with the lid axis)
//   law     F_n, a, M_max from contact_laws.h; a tangential LuGre element
//           (Coulomb level μF_n) and a torsional one (level M_max)
//   states  z_t,i and z_r,i, integrated by CVODE (BDF, Newton, a band linear
//           solver with the analytic, diagonal Jacobian); realistic σ0 makes
//           them stiff (rate σ0|v| ≈ 10³/s against a 1/120 s step)
//   output  τ = Σ_i (r_i·F_t,i + (n_i·z)·M_r,i), the torque the patches put on
//           the lid about its axis, plus per-finger F_n, a and slip state.
// CVODE failures never throw out of its callbacks: Step() reports them, the
// states are reset and the failure is counted.
#ifndef T2M_MODEL_SOFT_FINGER_MODEL_H_
#define T2M_MODEL_SOFT_FINGER_MODEL_H_

#include <memory>
#include <vector>

#include "model/contact_laws.h"

namespace t2m::model {

// How Step() integrates the bristle states over a step. With the inputs
// held over the step every state obeys ż = v − λz, λ = σ0|v|/g: linear,
// scalar and decoupled, so its exact solution is one exponential
// (kExact, ~0.1 µs per finger). CVODE (kCvode, BDF with error control) is
// the reference it is tested against: the same ODE to its tolerance.
enum class SoftFingerIntegrator { kExact, kCvode };

struct SoftFingerParams {
  SoftFingerIntegrator integrator = SoftFingerIntegrator::kExact;
  HertzParams hertz;
  LuGreParams tangential;
  LuGreParams torsional{1.0e3, 3.0, 1e-4, 1.0, 1.3, 0.1};  // per N·m of load
  // 1e-4 / 1e-8 take 20.8 CVODE steps per physics step in the lid env
  // against 40.7 at 1e-6 / 1e-10, with the committed policy's evaluation
  // unchanged to 4 digits (README, training throughput).
  double relative_tolerance = 1e-4;
  double absolute_tolerance = 1e-8;  // on z (m or rad)
  int max_steps = 5000;              // CVODE internal steps per Step()
};

struct FingerContactInput {
  double depth = 0, depth_rate = 0;
  double slip_velocity = 0, spin_velocity = 0;
  double lever_arm = 0, normal_alignment = 0;
};

struct FingerContactState {
  double normal_force = 0;        // N
  double patch_radius = 0;        // m
  double tangential_force = 0;    // N, on the lid, along the opening direction
  double torsional_torque = 0;    // N·m, about the contact normal
  double bristle = 0, twist = 0;  // z_t (m), z_r (rad)
  bool sliding = false;           // |z_t| near its sliding value g/σ0
};

struct StepReport {
  bool ok = true;
  int cvode_flag = 0;
  long internal_steps = 0;
};

class SoftFingerModel {
 public:
  SoftFingerModel(int fingers, const SoftFingerParams& params = {});
  ~SoftFingerModel();

  // Integrates the bristle states over dt with the given inputs and returns
  // the virtual torque on the lid (N·m), with params().integrator. On a
  // CVODE failure the states are reset to zero, the torque is 0 and
  // report->ok is false (the exact path cannot fail; internal_steps 0).
  double Step(const std::vector<FingerContactInput>& inputs, double dt,
              StepReport* report = nullptr);
  void Reset();

  int fingers() const { return fingers_; }
  const std::vector<FingerContactState>& contacts() const { return contacts_; }
  long failures() const { return failures_; }
  const SoftFingerParams& params() const { return params_; }

  // The ODE right-hand side and its analytic Jacobian (diagonal), for the
  // current inputs; public so that tests can check it by differences.
  void Rhs(const double* z, double* zdot) const;
  void Jacobian(const double* z, double* dense_jacobian) const;  // row-major
  double JacobianDiagonal(int k) const;  // ∂ż_k/∂z_k (no allocation)
  void SetInputs(const std::vector<FingerContactInput>& inputs);

 private:
  // z over dt: the closed form, or CVODE; false on a CVODE failure.
  bool IntegrateExactly(double dt, double* z) const;
  bool IntegrateWithCvode(double dt, StepReport* report);

  struct Sundials;
  int fingers_;
  SoftFingerParams params_;
  std::vector<LuGreElement> elements_;  // 2 per finger: tangential, torsional
  std::vector<FingerContactInput> inputs_;
  std::vector<FingerContactState> contacts_;
  std::unique_ptr<Sundials> sundials_;
  long failures_ = 0;
};

}  // namespace t2m::model

#endif  // T2M_MODEL_SOFT_FINGER_MODEL_H_
