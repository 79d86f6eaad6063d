#include "optimization/mpc/mpc_controller.h"
#include "optimization/gait/gait_trajectory.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "optimization/tracking/gait_controller.h"

namespace t2m::optimization {
namespace {
constexpr int kLoggedProblems = 5;  // per controller, then only counted
}  // namespace

MpcController::MpcController(std::shared_ptr<const sim::Scene> scene,
                             GaitTrajectory open_loop, GaitWarmStart warm,
                             const sim::JointValues& pregrasp,
                             const MpcParams& params)
    : scene_(std::move(scene)),
      open_loop_(std::move(open_loop)),
      warm_(std::move(warm)),
      pregrasp_(pregrasp),
      params_(params),
      estimator_(*scene_) {
  if (open_loop_.knots() < 2)
    throw std::invalid_argument("mpc: open-loop gait has < 2 knots");
  if (!(params_.time_scale == 0 || params_.time_scale >= 1))
    throw std::invalid_argument("mpc: time_scale must be 0 or >= 1");
  if (!(params_.hand_weight >= 0))
    throw std::invalid_argument("mpc: hand_weight must be >= 0");
}

void MpcController::Reset(const sim::ControlContext& context) {
  if (!(context.ema > 0 && context.ema <= 1))
    throw std::invalid_argument("mpc: ema must be in (0, 1]");
  context_ = context;
  time_scale_ = params_.time_scale > 0 ? params_.time_scale
                                       : TimeScaleFor(open_loop_, context);
  // A fresh worker per episode: its warm starts then do not depend on which
  // episodes ran before (evaluation is reproducible).
  worker_.reset();
  worker_ = std::make_unique<PlanWorker>(scene_, open_loop_.gait,
                                         open_loop_.params, warm_);
  plan_ = open_loop_;
  step_ = 0;
  in_cycles_ = false;
  cycle_start_ = params_.approach_time;
  pending_ = -1;
  feedback_ = {};
  lid_ = lid_at_last_cycle_ = 0;
  cycles_ = 0;
  smoothed_.fill(0);
}

void MpcController::Observe(const sim::ControlFeedback& feedback) {
  feedback_ = feedback;
}

sim::JointValues MpcController::TargetAt(double elapsed) const {
  return GaitTargetAt(plan_, elapsed / (plan_.params.period * time_scale_));
}

void MpcController::OnCycleStart(const sim::JointValues& q) {
  if (pending_ >= 0) {
    // A plan too late for this cycle is dropped: its holds were for now.
    if (std::optional<GaitTrajectory> plan =
            TakePlan(*worker_, pending_, params_.wait_for_plans, "mpc", stats_))
      plan_ = std::move(*plan);
    pending_ = -1;
  }
  // The next cycle starts where the lid will be after this one: it turned
  // by about as much as in the last cycle (half the plan's before the first).
  const double progress = lid_ - lid_at_last_cycle_;
  const bool first = cycles_++ == 0;  // this episode's first boundary
  lid_at_last_cycle_ = lid_;
  GaitStart start;
  start.lid_angle =
      lid_ + (first ? 0.5 * plan_.rotation : std::max(0.0, progress));
  start.has_hand = true;
  start.hand = q;
  start.hand_weight = params_.hand_weight;
  // Holds that run on into the next cycle began in this plan: they keep the
  // rim point this plan put them on (lid frame), not a periodic copy.
  start.has_held = params_.pin_held_contacts;
  for (int f = 0; f < sim::kNumFingers; ++f) {
    start.held.held[f] = plan_.schedule.hold_wraps[0][f];
    const int s = plan_.schedule.hold_start[0][f];
    if (start.held.held[f])
      start.held.psi[f] = plan_.contact_angles[f] -
                          (plan_.start_lid_angle + plan_.lid_angle[s]);
  }
  pending_ = worker_->Request(start);
  ++stats_.requested;
}

std::optional<GaitTrajectory> TakePlan(PlanWorker& worker, int64_t ticket,
                                       bool wait, const char* who,
                                       MpcStats& stats) {
  std::optional<PlanResult> result = worker.Take(ticket, wait);
  if (!result) {
    if (stats.late++ < kLoggedProblems)
      spdlog::warn("{}: plan not ready in time; the current plan continues",
                   who);
    return std::nullopt;
  }
  stats.solve_seconds.push_back(result->solve.seconds);
  if (!result->solve.ok()) {
    if (stats.failed++ < kLoggedProblems)
      spdlog::warn(
          "{}: re-solve failed ({} after {} iterations); the current plan "
          "continues",
          who, result->solve.solver_message, result->solve.iterations);
    return std::nullopt;
  }
  ++stats.used;
  return std::move(result->solve.trajectory);
}

std::string FormatMpcStats(const char* who, const MpcStats& stats,
                           bool lid_measured, double lid) {
  std::vector<double> t = stats.solve_seconds;
  std::sort(t.begin(), t.end());
  auto at = [&](double p) {
    return t.empty() ? 0.0 : t[static_cast<size_t>(p * (t.size() - 1))];
  };
  char text[256];
  std::snprintf(text, sizeof(text),
                "%s: %lld re-solves used, %lld failed, %lld late; re-solve "
                "p50 %.1f ms, p95 %.1f ms; lid %s %.3f rad",
                who, static_cast<long long>(stats.used),
                static_cast<long long>(stats.failed),
                static_cast<long long>(stats.late), 1e3 * at(0.5),
                1e3 * at(0.95), lid_measured ? "measured" : "estimated", lid);
  return text;
}

std::string MpcController::Summary() const {
  return FormatMpcStats("mpc", stats_, feedback_.lid_angle_known, lid_);
}

void MpcController::Act(const sim::ObservationLayout& layout, const double* obs,
                        double* action) {
  sim::JointValues q;
  std::copy(obs + layout.joint_position.offset,
            obs + layout.joint_position.offset + sim::kNumHandJoints,
            q.begin());
  if (step_ == 0) estimator_.Reset(feedback_.lid_angle, q);
  const double t = (step_ + 1) * context_.policy_dt;
  ++step_;

  // The lid: measured, or followed through the pads the plan holds it with.
  std::array<bool, sim::kNumFingers> holding{};
  if (in_cycles_ && !feedback_.lid_angle_known) {
    const double period = plan_.params.period * time_scale_;
    const double phase = std::clamp((t - cycle_start_) / period, 0.0, 1.0);
    const int k =
        std::min(static_cast<int>(phase * plan_.knots()), plan_.knots() - 1);
    for (int f = 0; f < sim::kNumFingers; ++f)
      holding[f] = plan_.schedule.contact[k][f];
  }
  // Forward kinematics only where it is needed (not in simulation).
  lid_ = feedback_.lid_angle_known ? feedback_.lid_angle
                                   : estimator_.Update(q, holding);

  if (!in_cycles_ && t >= params_.approach_time) {
    in_cycles_ = true;
    cycle_start_ = params_.approach_time;
    OnCycleStart(q);
  }
  const double period = plan_.params.period * time_scale_;
  while (in_cycles_ && t - cycle_start_ >= period) {
    cycle_start_ += period;
    OnCycleStart(q);
  }
  sim::JointValues target;
  if (!in_cycles_) {
    const double s = t / params_.approach_time;
    for (int i = 0; i < sim::kNumHandJoints; ++i)
      target[i] = pregrasp_[i] + s * (plan_.q[0][i] - pregrasp_[i]);
  } else {
    target = TargetAt(t - cycle_start_);
  }
  ActionToward(context_, target, obs + layout.previous_target.offset, smoothed_,
               action);
}

}  // namespace t2m::optimization
