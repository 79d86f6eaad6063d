#include "optimization/sampling/sampling_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace t2m::optimization {

SamplingController::SamplingController(
    std::shared_ptr<const sim::Scene> scene, const sim::EnvParams& planning,
    const std::shared_ptr<const sim::TactileEncoder>& encoder,
    const sim::JointValues& pregrasp, std::optional<GaitController> gait,
    const SamplingParams& params, bool real_time)
    : scene_(std::move(scene)),
      planning_(planning),
      planner_(*scene_, planning, encoder, pregrasp, params),
      gait_template_(std::move(gait)),
      real_time_(real_time),
      filter_(planning.control),
      loop_(planning.control.joint_ema, planning.control.joint_speed_limit,
            planning.control.substeps * planning.scene.timestep) {
  if (params.nominal == SamplingNominal::kGait && !gait_template_)
    throw std::invalid_argument(
        "sampling controller: nominal gait needs a gait trajectory");
  if (params.nominal == SamplingNominal::kPrevious) gait_template_.reset();
}

void SamplingController::Reset(const sim::ControlContext& context) {
  context_ = context;
  feedback_ = {};
  planner_.Reset();
  gait_ = gait_template_;
  if (gait_) gait_->Reset(context);
  step_ = 0;
  last_lid_angle_ = 0;
}

sim::MeasuredState SamplingController::Estimate(
    const sim::ObservationLayout& layout, const double* obs) {
  constexpr int kJoints = sim::kNumHandJoints;
  const double* q = obs + layout.joint_position.offset;
  const double* qd = obs + layout.joint_velocity.offset;
  const double* target = obs + layout.previous_target.offset;
  sim::JointValues observed_target;
  std::copy(target, target + kJoints, observed_target.begin());
  if (step_ == 0) {  // the episode's start: targets = joints, ā = 0
    filter_.Reset(observed_target);
    loop_.Reset(observed_target);
  }
  // The targets are observed; ā is only known to the replica.
  filter_.Restore(observed_target, filter_.smoothed());
  const sim::MeasuredState& predicted = planner_.predicted();
  const double gain = step_ == 0 ? 1.0 : planner_.params().joint_gain;
  sim::MeasuredState s;
  for (int i = 0; i < kJoints; ++i) {
    s.joint_position[i] = predicted.joint_position[i] +
                          gain * (q[i] - predicted.joint_position[i]);
    if (step_ == 0) s.joint_position[i] = q[i];
    s.joint_velocity[i] = qd[i];
  }
  s.target = observed_target;
  s.smoothed_action = filter_.smoothed();
  s.command = loop_.command();
  if (feedback_.lid_angle_known) {
    s.lid_angle = feedback_.lid_angle;
    s.lid_velocity =
        step_ == 0 ? 0 : (s.lid_angle - last_lid_angle_) / context_.policy_dt;
  } else if (step_ > 0) {  // the model's own prediction
    s.lid_angle = predicted.lid_angle;
    s.lid_velocity = predicted.lid_velocity;
  }
  last_lid_angle_ = s.lid_angle;
  return s;
}

namespace {

// Whether every value the planner starts from is a number.
bool Finite(const sim::MeasuredState& s) {
  auto all = [](const sim::JointValues& v) {
    return std::all_of(v.begin(), v.end(),
                       [](double x) { return std::isfinite(x); });
  };
  return all(s.joint_position) && all(s.joint_velocity) && all(s.target) &&
         std::isfinite(s.lid_angle) && std::isfinite(s.lid_velocity);
}

}  // namespace

void SamplingController::Act(const sim::ObservationLayout& layout,
                             const double* obs, double* action) {
  const sim::MeasuredState state = Estimate(layout, obs);
  if (!Finite(state)) {
    // A broken reading: no plan from it. The action 0 lets the targets
    // settle (ā decays); the replica and the plan stay as they were.
    ++stats_.skipped;
    std::fill(action, action + sim::kNumHandJoints, 0.0);
    filter_.Apply(action);
    ++step_;
    return;
  }
  const SamplingParams& p = planner_.params();
  const double budget =
      real_time_
          ? (p.budget_ms > 0 ? 1e-3 * p.budget_ms : 0.8 * context_.policy_dt)
          : 0;
  last_ = planner_.Plan(state, gait_ ? &*gait_ : nullptr, budget);
  ++stats_.plans;
  stats_.late += last_.late;
  stats_.rollouts += last_.rollouts;
  stats_.dropped += last_.dropped;
  stats_.improvement += last_.start_cost - last_.best_cost.back();
  stats_.physics_resets += last_.physics_resets;
  stats_.plan_seconds.push_back(last_.seconds);

  double base[sim::kNumHandJoints] = {};
  if (gait_) gait_->Act(layout, obs, base);
  const double clip = planning_.control.action_clip;
  const double* u = planner_.first_step();
  for (int j = 0; j < sim::kNumHandJoints; ++j)
    action[j] = std::clamp(base[j] + u[j], -clip, clip);
  // The replica follows what the env will do with this action.
  const sim::JointValues& target = filter_.Apply(action);
  for (int t = 0; t < planning_.TicksPerPolicyStep(); ++t) loop_.Tick(target);
  planner_.Shift();
  ++step_;
}

std::string SamplingController::Summary() const {
  std::vector<double> t = stats_.plan_seconds;
  std::sort(t.begin(), t.end());
  auto at = [&](double q) {
    return t.empty() ? 0.0 : t[static_cast<size_t>(q * (t.size() - 1))];
  };
  const double plans = std::max<long long>(1, stats_.plans);
  char text[384];
  std::snprintf(text, sizeof(text),
                "sampling: %lld plans (%lld late), %.1f rollouts/plan, %lld "
                "dropped; plan p50 %.1f ms, p95 %.1f ms; cost %.3f per plan "
                "below the shifted plan; %lld skipped (non-finite "
                "measurement), %lld rollout physics resets",
                stats_.plans, stats_.late, stats_.rollouts / plans,
                stats_.dropped, 1e3 * at(0.5), 1e3 * at(0.95),
                stats_.improvement / plans, stats_.skipped,
                stats_.physics_resets);
  return text;
}

}  // namespace t2m::optimization
