#include "optimization/tracking/gait_controller.h"
#include "optimization/gait/gait_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace t2m::optimization {

GaitController::GaitController(GaitTrajectory gait,
                               const sim::JointValues& pregrasp,
                               const GaitControllerParams& params)
    : gait_(std::move(gait)), pregrasp_(pregrasp), params_(params) {
  if (gait_.knots() < 2)
    throw std::invalid_argument("gait controller: trajectory has < 2 knots");
  if (!(params_.time_scale >= 0 && std::isfinite(params_.time_scale)))
    throw std::invalid_argument(
        "gait controller: time_scale must be 0 (fit the control rate) or > 0");
}

double TimeScaleFor(const GaitTrajectory& gait,
                    const sim::ControlContext& context) {
  double fastest = 0;  // rad/s
  for (int k = 0; k < gait.knots(); ++k) {
    const int next = (k + 1) % gait.knots();
    for (int j = 0; j < sim::kNumHandJoints; ++j)
      fastest = std::max(fastest,
                         std::abs(gait.q[next][j] - gait.q[k][j]) / gait.dt());
  }
  const double allowed = 0.8 * context.action_scale / context.policy_dt;
  return std::max(1.0, fastest / allowed);
}

void GaitController::Reset(const sim::ControlContext& context) {
  if (!(context.ema > 0 && context.ema <= 1))
    throw std::invalid_argument("gait controller: ema must be in (0, 1]");
  context_ = context;
  time_scale_ = params_.time_scale > 0 ? params_.time_scale
                                       : TimeScaleFor(gait_, context);
  step_ = 0;
  smoothed_.fill(0);
}

sim::JointValues GaitController::TargetAt(double t) const {
  sim::JointValues out;
  if (t < params_.approach_time) {
    const double s = t / params_.approach_time;
    for (int i = 0; i < sim::kNumHandJoints; ++i)
      out[i] = pregrasp_[i] + s * (gait_.q[0][i] - pregrasp_[i]);
    return out;
  }
  const double period = gait_.params.period * time_scale_;
  return GaitTargetAt(gait_,
                      std::fmod((t - params_.approach_time) / period, 1.0));
}

sim::JointValues GaitTargetAt(const GaitTrajectory& gait, double phase) {
  const double u = std::clamp(phase, 0.0, 1.0) * gait.knots();
  const int k = std::min(static_cast<int>(u), gait.knots() - 1);
  const int next = (k + 1) % gait.knots();
  const double s = u - k;
  sim::JointValues out;
  for (int i = 0; i < sim::kNumHandJoints; ++i)
    out[i] = gait.q[k][i] + s * (gait.q[next][i] - gait.q[k][i]);
  return out;
}

void ActionToward(const sim::ControlContext& context,
                  const sim::JointValues& target, const double* previous,
                  sim::JointValues& smoothed, double* action) {
  const double eta = context.ema;
  for (int i = 0; i < sim::kNumHandJoints; ++i) {
    // Wanted filtered action d; the env applies ā = η·a + (1−η)·ā_prev.
    const double d = (target[i] - previous[i]) / context.action_scale;
    const double a = std::clamp((d - (1 - eta) * smoothed[i]) / eta, -1.0, 1.0);
    smoothed[i] = eta * a + (1 - eta) * smoothed[i];
    action[i] = a;
  }
}

void GaitController::Act(const sim::ObservationLayout& layout,
                         const double* obs, double* action) {
  const sim::JointValues target = TargetAt((step_ + 1) * context_.policy_dt);
  ++step_;
  ActionToward(context_, target, obs + layout.previous_target.offset, smoothed_,
               action);
}

}  // namespace t2m::optimization
