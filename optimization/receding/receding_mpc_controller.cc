#include "optimization/receding/receding_mpc_controller.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "optimization/tracking/gait_controller.h"

namespace t2m::optimization {

RecedingMpcController::RecedingMpcController(
    std::shared_ptr<const sim::Scene> scene, GaitTrajectory cycle,
    GaitWarmStart solution, const sim::JointValues& pregrasp,
    const RecedingMpcParams& params)
    : scene_(std::move(scene)),
      cycle_(std::move(cycle)),
      solution_(std::move(solution)),
      pregrasp_(pregrasp),
      params_(params),
      estimator_(*scene_),
      locator_(*scene_, cycle_.params) {
  if (cycle_.knots() < 4)
    throw std::invalid_argument("receding mpc: the gait has < 4 knots");
  if (params_.replan_knots < 1 || params_.replan_knots >= cycle_.knots())
    throw std::invalid_argument(
        "receding mpc: replan_knots must be in [1, K) (K = " +
        std::to_string(cycle_.knots()) + ")");
  if (!(params_.time_scale == 0 || params_.time_scale >= 1))
    throw std::invalid_argument("receding mpc: time_scale must be 0 or >= 1");
  if (!(params_.hand_weight >= 0))
    throw std::invalid_argument("receding mpc: hand_weight must be >= 0");
  if (!(params_.approach_time > 0))
    throw std::invalid_argument("receding mpc: approach_time must be > 0");
}

void RecedingMpcController::Reset(const sim::ControlContext& context) {
  if (!(context.ema > 0 && context.ema <= 1))
    throw std::invalid_argument("receding mpc: ema must be in (0, 1]");
  context_ = context;
  time_scale_ = params_.time_scale > 0 ? params_.time_scale
                                       : TimeScaleFor(cycle_, context);
  knot_seconds_ = cycle_.dt() * time_scale_;
  // A fresh worker per episode: its warm starts then do not depend on which
  // episodes ran before (evaluation is reproducible).
  worker_.reset();
  worker_ = std::make_unique<PlanWorker>(
      scene_, std::make_unique<RecedingGaitSolver>(*scene_, cycle_, solution_,
                                                   params_.solver));
  plan_ = cycle_;
  step_ = 0;
  in_gait_ = false;
  plan_knot_ = 0;
  next_boundary_ = params_.replan_knots;
  pending_ = -1;
  first_plan_ = false;
  feedback_ = {};
  lid_ = 0;
  smoothed_.fill(0);
}

void RecedingMpcController::Observe(const sim::ControlFeedback& feedback) {
  feedback_ = feedback;
}

double RecedingMpcController::PlanLidAt(int64_t u) const {
  const int64_t knots = plan_.knots();
  const int64_t k = u % knots, cycles = u / knots;
  return plan_.start_lid_angle + plan_.lid_angle[k] + cycles * plan_.rotation;
}

void RecedingMpcController::RequestHorizon(int64_t knot,
                                           const sim::JointValues& q) {
  const int knots = cycle_.knots();
  const int64_t now = knot - params_.replan_knots;  // the knot we are at
  const int64_t at = knot - plan_knot_;  // that knot in the current plan
  GaitStart start;
  start.phase = static_cast<int>(knot % knots);
  // The lid as measured now, advanced by what the plan expects until then.
  start.lid_angle = lid_ + PlanLidAt(at) - PlanLidAt(now - plan_knot_);
  start.has_hand = true;
  start.hand = plan_.q[at % knots];  // the command in effect at that knot
  start.hand_weight = params_.hand_weight;
  // Holds that began before the horizon keep where the pads are: measured
  // for pads holding from now on, the plan's for pads landing before then.
  start.has_held = true;
  const KnotSchedule& cycle = cycle_.schedule;
  for (int f = 0; f < sim::kNumFingers; ++f) {
    const bool held = cycle.contact[start.phase][f] &&
                      cycle.contact[(start.phase + knots - 1) % knots][f];
    start.held.held[f] = held;
    if (!held) continue;
    bool holding_since_now = true;
    for (int64_t k = now; k <= knot; ++k)
      holding_since_now = holding_since_now && cycle.contact[k % knots][f];
    // The plan's rim point, moved toward the measured pad by at most
    // held_correction per re-solve (the measured point as such made
    // polygon re-solves infeasible: docs/results/receding_mpc.md).
    const double planned = locator_.Psi(plan_.q[at % knots], PlanLidAt(at), f);
    double correction = 0;
    if (holding_since_now)
      correction = std::clamp(
          std::remainder(locator_.Psi(q, lid_, f) - planned, 2 * M_PI),
          -params_.held_correction, params_.held_correction);
    start.held.psi[f] = planned + correction;
  }
  pending_ = worker_->Request(start);
  ++stats_.requested;
}

void RecedingMpcController::TakeFirstPlan(bool approach_over) {
  // Simulation waits for it at once (reproducible); real time takes it when
  // it is ready, or goes on with the cycle when the approach is over.
  std::optional<PlanResult> result =
      worker_->Take(pending_, params_.wait_for_plans);
  if (!result) {
    if (!approach_over) return;
    ++stats_.late;
    spdlog::warn("receding mpc: first plan not ready after the approach");
  } else {
    stats_.solve_seconds.push_back(result->solve.seconds);
    if (result->solve.ok()) {
      plan_ = std::move(result->solve.trajectory);
      first_plan_ = true;
      ++stats_.used;
    } else {
      ++stats_.failed;
      spdlog::warn("receding mpc: first plan failed ({}); tracking the cycle",
                   result->solve.solver_message);
    }
  }
  pending_ = -1;
}

void RecedingMpcController::OnBoundary(const sim::JointValues& q) {
  const int64_t knot = next_boundary_;
  if (pending_ >= 0) {
    if (std::optional<GaitTrajectory> plan =
            TakePlan(*worker_, pending_, params_.wait_for_plans, "receding mpc",
                     stats_)) {
      plan_ = std::move(*plan);
      plan_knot_ = knot;
    }
    pending_ = -1;
  }
  next_boundary_ = knot + params_.replan_knots;
  RequestHorizon(next_boundary_, q);
}

std::string RecedingMpcController::Summary() const {
  return FormatMpcStats("receding mpc", stats_, feedback_.lid_angle_known,
                        lid_);
}

void RecedingMpcController::Act(const sim::ObservationLayout& layout,
                                const double* obs, double* action) {
  sim::JointValues q;
  std::copy(obs + layout.joint_position.offset,
            obs + layout.joint_position.offset + sim::kNumHandJoints,
            q.begin());
  if (step_ == 0) estimator_.Reset(feedback_.lid_angle, q);
  const double t = (step_ + 1) * context_.policy_dt;
  ++step_;
  const double u = (t - params_.approach_time) / knot_seconds_;  // gait clock
  const int knots = cycle_.knots();

  // The lid: measured, or followed through the pads the schedule holds.
  std::array<bool, sim::kNumFingers> holding{};
  if (in_gait_ && !feedback_.lid_angle_known)
    holding = cycle_.schedule.contact[static_cast<int64_t>(u) % knots];
  lid_ = feedback_.lid_angle_known ? feedback_.lid_angle
                                   : estimator_.Update(q, holding);

  if (step_ == 1) {
    // The first horizon, during the approach: solved cold where the lid is
    // (the cycle was solved at angle 0; a polygon turned otherwise has its
    // faces elsewhere), no command in effect yet, every hold fresh.
    GaitStart first;
    first.cold = true;
    first.lid_angle = lid_;
    pending_ = worker_->Request(first);
    ++stats_.requested;
  }
  if (!in_gait_ && pending_ >= 0) TakeFirstPlan(t >= params_.approach_time);
  if (!in_gait_ && t >= params_.approach_time) {
    in_gait_ = true;
    if (!first_plan_) plan_.start_lid_angle = lid_;  // the cycle, placed
    RequestHorizon(next_boundary_, q);
  }
  sim::JointValues target;
  if (!in_gait_) {
    const double s = t / params_.approach_time;
    for (int i = 0; i < sim::kNumHandJoints; ++i)
      target[i] = pregrasp_[i] + s * (plan_.q[0][i] - pregrasp_[i]);
  } else {
    while (u >= static_cast<double>(next_boundary_)) OnBoundary(q);
    // Past the plan's end (after failed re-solves) it repeats as a cycle.
    const double in_plan = std::fmod(u - plan_knot_, knots);
    target = GaitTargetAt(plan_, in_plan / knots);
  }
  ActionToward(context_, target, obs + layout.previous_target.offset, smoothed_,
               action);
}

}  // namespace t2m::optimization
