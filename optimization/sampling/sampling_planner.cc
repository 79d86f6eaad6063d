#include "optimization/sampling/sampling_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "common/stopwatch.h"
#include "sim/scene/scene_fields.h"

namespace t2m::optimization {
namespace {

constexpr int kJoints = sim::kNumHandJoints;
constexpr int kMaxObs = 512;  // as LidEnv's observation bound
constexpr double kInf = std::numeric_limits<double>::infinity();

// The expected value of a per-episode scale: the middle of its range.
void ToMiddle(std::array<double, 2>& range) {
  const double middle = 0.5 * (range[0] + range[1]);
  range = {middle, middle};
}

}  // namespace

sim::EnvParams PlanningEnvParams(const sim::EnvParams& env, double control_rate,
                                 int physics_substeps) {
  sim::EnvParams p = env;
  if (physics_substeps > 0 && physics_substeps != env.control.substeps) {
    const double tick = env.scene.timestep * env.control.substeps;  // s
    p.control.substeps = physics_substeps;
    p.scene.timestep = tick / physics_substeps;
  }
  sim::RandomizationParams& r = p.randomization;
  r.action_noise = r.joint_noise = false;
  if (r.lid_friction) {
    const double middle = 0.5 * (r.lid_friction_min + r.lid_friction_max);
    r.lid_friction_min = r.lid_friction_max = middle;
  }
  r.lid_shapes.clear();
  r.lid_radius = false;
  for (auto* range :
       {&r.actuator_kp, &r.joint_damping, &r.joint_friction,
        &r.fingertip_friction, &r.lid_sliding_friction, &r.lid_mass})
    ToMiddle(*range);
  r.lid_position = 0;
  r.observation_noise_std = r.action_latency = r.frame_latency = 0;
  r.action_drop = 0;
  // Rollouts are short; the episode limit must not truncate them.
  p.control.episode_seconds = 1e6;  // the largest the key allows
  if (control_rate > 0 && std::abs(control_rate - env.PolicyRate()) > 1e-6)
    p.control.policy_rate = control_rate;
  return p;
}

std::shared_ptr<const sim::Scene> PlanningScene(
    std::shared_ptr<const sim::Scene> scene, const sim::EnvParams& planning) {
  if (sim::FirstSceneDifference(scene->params(), planning.scene).empty())
    return scene;
  return std::make_shared<const sim::Scene>(planning.scene);
}

SamplingPlanner::SamplingPlanner(
    const sim::Scene& scene, const sim::EnvParams& planning,
    const std::shared_ptr<const sim::TactileEncoder>& encoder,
    const sim::JointValues& pregrasp, const SamplingParams& params)
    : params_(params),
      horizon_(params.horizon),
      knots_(params.knots > 1 && params.knots < params.horizon
                 ? params.knots
                 : params.horizon),
      pool_(params.threads) {
  for (int t = 0; t < params.threads; ++t)
    envs_.push_back(
        std::make_unique<sim::LidEnv>(scene, planning, encoder, pregrasp));
  plan_.assign(action_size(), 0.0);
  candidates_.assign(static_cast<size_t>(params.rollouts) * action_size(), 0);
  costs_.assign(params.rollouts, kInf);
  mean_.assign(action_size(), 0.0);
  std_.assign(action_size(), params.noise_std);
  firsts_.resize(params.rollouts);
  Reset();
}

void SamplingPlanner::Reset() {
  rng_.seed(params_.seed);
  normal_.reset();
  std::fill(plan_.begin(), plan_.end(), 0.0);
  predicted_ = {};
}

double SamplingPlanner::Rollout(sim::LidEnv& env,
                                const sim::MeasuredState& state,
                                const GaitController* gait, const double* steps,
                                sim::MeasuredState* first) const {
  env.SetMeasuredState(state);
  std::optional<GaitController> nominal;
  if (gait) nominal.emplace(*gait);
  const double clip = env.params().control.action_clip;
  double obs[kMaxObs];
  double base[kJoints] = {};
  double action[kJoints];
  double cost = 0;
  double u[kJoints];
  for (int t = 0; t < horizon_; ++t) {
    if (nominal) {
      env.ObservationDouble(obs);
      nominal->Act(env.layout(), obs, base);
    }
    StepAt(steps, t, u);
    for (int j = 0; j < kJoints; ++j)
      action[j] = std::clamp(base[j] + u[j], -clip, clip);
    const sim::StepResult r = env.Step(action);
    cost -= params_.rotation_weight * r.lid_delta +
            params_.reward_weight * r.reward.total;
    if (t == 0 && first) *first = env.CurrentState();
    if (r.physics_reset) physics_resets_.fetch_add(1);
    if (r.terminated) {  // lost the lid (or the physics failed)
      return cost + params_.termination_cost;
    }
  }
  return cost - params_.velocity_weight * env.scene().LidVelocity(env.data());
}

void SamplingPlanner::RolloutAll(int n, const sim::MeasuredState& state,
                                 const GaitController* gait, double deadline,
                                 PlanReport& report) {
  const common::Stopwatch clock;
  std::vector<char> done(n, 0);
  pool_.ParallelFor(n, [&](int begin, int end) {
    sim::LidEnv& env = *envs_[pool_.ChunkOf(n, begin)];
    for (int k = begin; k < end; ++k) {
      // Candidate 0 (the current plan) always runs: a plan always exists.
      if (k > 0 && deadline > 0 && clock.Seconds() > deadline) {
        costs_[k] = kInf;
        continue;
      }
      costs_[k] =
          Rollout(env, state, gait,
                  candidates_.data() + static_cast<size_t>(k) * action_size(),
                  &firsts_[k]);
      done[k] = 1;
    }
  });
  const int rolled = static_cast<int>(std::count(done.begin(), done.end(), 1));
  report.rollouts += rolled;
  report.physics_resets += physics_resets_.exchange(0);
  report.dropped += n - rolled;
  if (rolled < n) report.late = true;
}

PlanReport SamplingPlanner::Plan(const sim::MeasuredState& state,
                                 const GaitController* gait,
                                 double budget_seconds) {
  const common::Stopwatch clock;
  PlanReport report;
  const int n = params_.rollouts, size = action_size();
  const double bound = params_.nominal == SamplingNominal::kPrevious
                           ? envs_[0]->params().control.action_clip
                           : 2 * envs_[0]->params().control.action_clip;
  mean_ = plan_;
  std::fill(std_.begin(), std_.end(), params_.noise_std);
  double best = kInf;
  std::vector<int> order(n);
  for (int it = 0; it < params_.iterations; ++it) {
    // All noise is drawn here, in candidate order: the same candidates
    // whatever the thread count.
    std::copy(plan_.begin(), plan_.end(), candidates_.begin());
    for (int k = 1; k < n; ++k) {
      double* c = candidates_.data() + static_cast<size_t>(k) * size;
      for (int i = 0; i < size; ++i)
        c[i] = std::clamp(mean_[i] + std_[i] * normal_(rng_), -bound, bound);
    }
    const double left = budget_seconds > 0
                            ? std::max(1e-9, budget_seconds - clock.Seconds())
                            : 0;
    if (budget_seconds > 0 && it > 0 && clock.Seconds() > budget_seconds) {
      report.late = true;
      break;
    }
    RolloutAll(n, state, gait, left, report);
    if (it == 0) report.start_cost = costs_[0];
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return costs_[a] < costs_[b]; });
    if (costs_[order[0]] < best || it == 0) {
      best = costs_[order[0]];
      const double* c =
          candidates_.data() + static_cast<size_t>(order[0]) * size;
      std::copy(c, c + size, plan_.begin());
      predicted_ = firsts_[order[0]];
    }
    report.best_cost.push_back(best);
    if (params_.iterations == 1) break;
    // CEM: the distribution refit to the elites (of those rolled out).
    const int elites =
        std::max(1, std::min(params_.elites,
                             static_cast<int>(std::count_if(
                                 costs_.begin(), costs_.end(),
                                 [](double c) { return std::isfinite(c); }))));
    for (int i = 0; i < size; ++i) {
      double sum = 0, sum2 = 0;
      for (int e = 0; e < elites; ++e) {
        const double v = candidates_[static_cast<size_t>(order[e]) * size + i];
        sum += v;
        sum2 += v * v;
      }
      const double m = sum / elites;
      mean_[i] = m;
      std_[i] = std::max(params_.min_std,
                         std::sqrt(std::max(0.0, sum2 / elites - m * m)));
    }
  }
  report.seconds = clock.Seconds();
  return report;
}

void SamplingPlanner::StepAt(const double* knots, int t, double* out) const {
  if (knots_ == horizon_) {  // one knot per step
    std::copy(knots + t * kJoints, knots + (t + 1) * kJoints, out);
    return;
  }
  const double u = static_cast<double>(t) * (knots_ - 1) / (horizon_ - 1);
  const int k = std::min(static_cast<int>(u), knots_ - 2);
  const double s = u - k;
  const double* a = knots + k * kJoints;
  const double* b = a + kJoints;
  for (int j = 0; j < kJoints; ++j) out[j] = a[j] + s * (b[j] - a[j]);
}

void SamplingPlanner::Shift() {
  const bool residual = params_.nominal == SamplingNominal::kGait;
  const std::vector<double> old = plan_;
  // Knot k moves to where the plan is one step later; the step after the
  // horizon's end is the held last knot, or zero for a residual.
  const double spacing =
      knots_ > 1 ? static_cast<double>(horizon_ - 1) / (knots_ - 1) : 1;
  for (int k = 0; k < knots_; ++k) {
    const double t = k * spacing + 1;  // in steps
    double* out = plan_.data() + k * kJoints;
    if (t <= horizon_ - 1) {
      if (knots_ == horizon_) {
        std::copy(old.begin() + (k + 1) * kJoints,
                  old.begin() + (k + 2) * kJoints, out);
        continue;
      }
      const double u = t / spacing;
      const int i = std::min(static_cast<int>(u), knots_ - 2);
      const double s = u - i;
      for (int j = 0; j < kJoints; ++j)
        out[j] = old[i * kJoints + j] +
                 s * (old[(i + 1) * kJoints + j] - old[i * kJoints + j]);
    } else {  // beyond the last knot: between it and what follows the end
      const double s = (t - (horizon_ - 1)) / spacing;  // in (0, 1]
      for (int j = 0; j < kJoints; ++j) {
        const double last = old[(knots_ - 1) * kJoints + j];
        const double after = residual ? 0.0 : last;
        out[j] = last + std::min(1.0, s) * (after - last);
      }
    }
  }
}

}  // namespace t2m::optimization
