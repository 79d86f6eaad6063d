#include "model/soft_finger_model.h"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <sunmatrix/sunmatrix_band.h>

#include <cmath>
#include <stdexcept>

#include "model/sundials_handles.h"

namespace t2m::model {
namespace {

int RhsCallback(sunrealtype, N_Vector y, N_Vector ydot, void* user) {
  // No exception may cross into CVODE's C frames.
  try {
    static_cast<const SoftFingerModel*>(user)->Rhs(N_VGetArrayPointer(y),
                                                   N_VGetArrayPointer(ydot));
    return 0;
  } catch (...) {
    return -1;  // unrecoverable: CVode returns an error
  }
}

int JacobianCallback(sunrealtype, N_Vector y, N_Vector, SUNMatrix jac,
                     void* user, N_Vector, N_Vector, N_Vector) {
  try {
    const auto* model = static_cast<const SoftFingerModel*>(user);
    (void)y;  // the Jacobian is diagonal and independent of z (see Jacobian())
    SUNMatZero(jac);
    for (int k = 0; k < 2 * model->fingers(); ++k)
      SM_ELEMENT_B(jac, k, k) = model->JacobianDiagonal(k);
    return 0;
  } catch (...) {
    return -1;
  }
}

// CVODE prints errors to stderr by default; we report them ourselves.
void SilentErrorHandler(int, const char*, const char*, char*, void*) {}

}  // namespace

struct SoftFingerModel::Sundials {
  SunContext context;
  SunVector y;
  SunBandMatrix matrix;
  SunBandSolver solver;
  CvodeMemory cvode;
  explicit Sundials(int n)
      : y(n, context.get()),
        matrix(n, 0, context.get()),
        solver(y.get(), matrix.get(), context.get()),
        cvode(context.get()) {}
};

SoftFingerModel::SoftFingerModel(int fingers, const SoftFingerParams& params)
    : fingers_(fingers),
      params_(params),
      elements_(2 * fingers),
      inputs_(fingers),
      contacts_(fingers),
      sundials_(std::make_unique<Sundials>(2 * fingers)) {
  if (fingers < 1)
    throw std::invalid_argument("SoftFingerModel needs >= 1 finger");
  void* cv = sundials_->cvode.get();
  N_VConst(0.0, sundials_->y.get());
  if (CVodeInit(cv, RhsCallback, 0.0, sundials_->y.get()) != CV_SUCCESS ||
      CVodeSStolerances(cv, params.relative_tolerance,
                        params.absolute_tolerance) != CV_SUCCESS ||
      CVodeSetUserData(cv, this) != CV_SUCCESS ||
      CVodeSetLinearSolver(cv, sundials_->solver.get(),
                           sundials_->matrix.get()) != CV_SUCCESS ||
      CVodeSetJacFn(cv, JacobianCallback) != CV_SUCCESS ||
      CVodeSetMaxNumSteps(cv, params.max_steps) != CV_SUCCESS ||
      CVodeSetErrHandlerFn(cv, SilentErrorHandler, nullptr) != CV_SUCCESS)
    throw std::runtime_error("CVODE set-up failed");
}

SoftFingerModel::~SoftFingerModel() = default;

void SoftFingerModel::Reset() {
  N_VConst(0.0, sundials_->y.get());
  CVodeReInit(sundials_->cvode.get(), 0.0, sundials_->y.get());
  for (auto& c : contacts_) c = {};
}

void SoftFingerModel::SetInputs(const std::vector<FingerContactInput>& inputs) {
  if (static_cast<int>(inputs.size()) != fingers_)
    throw std::invalid_argument(
        "SoftFingerModel: expected " + std::to_string(fingers_) +
        " finger inputs, got " + std::to_string(inputs.size()));
  inputs_ = inputs;
  for (int i = 0; i < fingers_; ++i) {
    const FingerContactInput& in = inputs[i];
    FingerContactState& c = contacts_[i];
    c.normal_force = HertzNormalForce(params_.hertz, in.depth, in.depth_rate);
    c.patch_radius = PatchRadius(params_.hertz, c.normal_force);
    elements_[2 * i] =
        MakeLuGre(params_.tangential, params_.tangential.mu * c.normal_force,
                  in.slip_velocity);
    const double torsion_level =
        TorsionalCapacity(params_.torsional.mu, c.patch_radius, c.normal_force);
    elements_[2 * i + 1] =
        MakeLuGre(params_.torsional, torsion_level, in.spin_velocity);
  }
  // An unloaded contact has no bristles: its states relax to zero.
  double* z = sundials_->y.data();
  for (int k = 0; k < 2 * fingers_; ++k)
    if (elements_[k].g <= 0) z[k] = 0;
}

void SoftFingerModel::Rhs(const double* z, double* zdot) const {
  for (int k = 0; k < 2 * fingers_; ++k) zdot[k] = elements_[k].Rate(z[k]);
}

double SoftFingerModel::JacobianDiagonal(int k) const {
  return elements_[k].RateJacobian();
}

void SoftFingerModel::Jacobian(const double* z, double* jac) const {
  (void)z;  // ż_k depends on z_k only, linearly for inputs held over a step
  const int n = 2 * fingers_;
  for (int k = 0; k < n * n; ++k) jac[k] = 0;
  for (int k = 0; k < n; ++k) jac[k * n + k] = elements_[k].RateJacobian();
}

bool SoftFingerModel::IntegrateExactly(double dt, double* z) const {
  for (int k = 0; k < 2 * fingers_; ++k) {
    const LuGreElement& e = elements_[k];
    const double rate = -e.RateJacobian();  // λ = σ0|v|/g ≥ 0
    // A NaN input (physics blew up) is a failure, as CVODE's would be.
    if (!std::isfinite(e.g) || !std::isfinite(e.v) || !std::isfinite(rate))
      return false;
    if (e.g <= 0) {
      z[k] = 0;  // no load, no bristle
    } else if (rate > 0) {
      // z(dt) = z_ss + (z0 − z_ss)·e^{−λ dt}, z_ss = v/λ (= ±g/σ0)
      const double steady = e.v / rate;
      z[k] = steady + (z[k] - steady) * std::exp(-rate * dt);
    }  // v = 0: ż = 0, z holds
  }
  return true;
}

bool SoftFingerModel::IntegrateWithCvode(double dt, StepReport* report) {
  void* cv = sundials_->cvode.get();
  // Restart from the current states: the inputs (and the ODE) change at
  // every step, so CVODE's history must not carry over.
  CVodeReInit(cv, 0.0, sundials_->y.get());
  // A first step of dt/4 skips CVODE's initial-step estimation (extra RHS
  // evaluations); error control still shrinks it if needed.
  CVodeSetInitStep(cv, dt / 4);
  double t = 0;
  const int flag = CVode(cv, dt, sundials_->y.get(), &t, CV_NORMAL);
  long steps = 0;
  CVodeGetNumSteps(cv, &steps);
  if (report) *report = {flag >= 0, flag, steps};
  return flag >= 0;
}

double SoftFingerModel::Step(const std::vector<FingerContactInput>& inputs,
                             double dt, StepReport* report) {
  SetInputs(inputs);
  double* z = sundials_->y.data();
  bool ok = true;
  if (params_.integrator == SoftFingerIntegrator::kExact) {
    ok = IntegrateExactly(dt, z);
    if (report) *report = {ok, ok ? 0 : -1, 0};
  } else {
    ok = IntegrateWithCvode(dt, report);
  }
  for (int k = 0; ok && k < 2 * fingers_; ++k) ok = std::isfinite(z[k]);
  if (!ok) {
    ++failures_;
    Reset();
    return 0.0;
  }
  double torque = 0;
  for (int i = 0; i < fingers_; ++i) {
    FingerContactState& c = contacts_[i];
    const LuGreElement& t_el = elements_[2 * i];
    const LuGreElement& r_el = elements_[2 * i + 1];
    c.bristle = z[2 * i];
    c.twist = z[2 * i + 1];
    c.tangential_force = t_el.Force(c.bristle);
    c.torsional_torque = r_el.Force(c.twist);
    c.sliding = t_el.g > 0 && std::abs(c.bristle) > 0.9 * t_el.g / t_el.sigma0;
    torque += inputs_[i].lever_arm * c.tangential_force +
              inputs_[i].normal_alignment * c.torsional_torque;
  }
  return torque;
}

}  // namespace t2m::model
