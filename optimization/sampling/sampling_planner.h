// Predictive sampling / CEM on the env's own MuJoCo model, in the manner of
// mujoco_mpc's planners: candidate action sequences (the current plan and
// Gaussian perturbations of it) are rolled out over a short horizon in
// planning envs (the same scene, virtual torque and action pipeline, the
// expected physics, no noise) and scored with a cost from the task; the
// best becomes the plan. With a nominal gait the plan is a residual on the
// gait's actions, so the rollouts gait as the Ipopt solution does and the
// sampling corrects it where the measured state has drifted from it.
#ifndef T2M_OPTIMIZATION_SAMPLING_SAMPLING_PLANNER_H_
#define T2M_OPTIMIZATION_SAMPLING_SAMPLING_PLANNER_H_

#include <atomic>
#include <memory>
#include <random>
#include <vector>

#include "common/thread_pool.h"
#include "optimization/sampling/sampling_params.h"
#include "optimization/tracking/gait_controller.h"
#include "sim/task/env_assembly.h"
#include "sim/task/lid_env.h"

namespace t2m::optimization {

struct PlanReport {
  double start_cost = 0;          // the plan it started from (candidate 0)
  std::vector<double> best_cost;  // per iteration, best so far
  int rollouts = 0;               // rolled out
  int dropped = 0;                // skipped at the deadline
  int physics_resets = 0;         // rollouts whose physics failed
  bool late = false;              // the budget ran out before the end
  double seconds = 0;             // wall time of the plan
};

// The env a planner rolls out in: `env`'s parameters at `control_rate` (Hz,
// 0: the env's own), every randomized physics scale at the middle of its
// range, no noise, latency or drops; with `physics_substeps` > 0 that many
// physics steps per joint-loop tick (a coarser planning model: cheaper
// rollouts, more of them per plan).
sim::EnvParams PlanningEnvParams(const sim::EnvParams& env, double control_rate,
                                 int physics_substeps = 0);
// The scene the planning envs step: `scene` itself when `planning` has its
// parameters, else one compiled for `planning` (its own timestep).
std::shared_ptr<const sim::Scene> PlanningScene(
    std::shared_ptr<const sim::Scene> scene, const sim::EnvParams& planning);

class SamplingPlanner {
 public:
  // `planning` is from PlanningEnvParams; `scene` must outlive the planner.
  SamplingPlanner(const sim::Scene& scene, const sim::EnvParams& planning,
                  const std::shared_ptr<const sim::TactileEncoder>& encoder,
                  const sim::JointValues& pregrasp,
                  const SamplingParams& params);

  // A new episode: the plan is zero, the sampling stream reseeded.
  void Reset();
  // Improves the plan from `state`. `gait` (null for nominal: previous) is
  // the gait controller as it stands before this step; every rollout plays
  // a copy of it. `budget_seconds` > 0 stops starting rollouts after that
  // long (real time); 0 rolls out every candidate (deterministic).
  PlanReport Plan(const sim::MeasuredState& state, const GaitController* gait,
                  double budget_seconds);
  // The plan's first step: an offset on the gait's action, or the action.
  const double* first_step() const { return plan_.data(); }
  // The plan at policy step t of the horizon (spline between the knots).
  void StepAt(const double* knots, int t, double* out) const;
  // The best rollout's state after its first step (the model's prediction
  // of the next measurement).
  const sim::MeasuredState& predicted() const { return predicted_; }
  // Drops the step just applied: the plan moves one step on (its knots
  // resampled a step later); past its end it holds its last value
  // (nominal: previous) or goes to zero (a gait residual).
  void Shift();
  const SamplingParams& params() const { return params_; }
  // Values a plan has: knots × 22.
  int action_size() const { return knots_ * sim::kNumHandJoints; }
  int knots() const { return knots_; }

 private:
  // Cost of one candidate from `state`; fills `first` with the state after
  // its first step when given.
  double Rollout(sim::LidEnv& env, const sim::MeasuredState& state,
                 const GaitController* gait, const double* steps,
                 sim::MeasuredState* first) const;
  // Rolls out candidates [0, n) into costs_ (+inf where dropped).
  void RolloutAll(int n, const sim::MeasuredState& state,
                  const GaitController* gait, double deadline,
                  PlanReport& report);

  SamplingParams params_;
  int horizon_;
  int knots_;  // knot k at step k·(horizon − 1)/(knots − 1)
  std::vector<std::unique_ptr<sim::LidEnv>> envs_;  // one per thread
  common::ThreadPool pool_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<double> plan_;        // knots × 22
  std::vector<double> candidates_;  // rollouts × horizon × 22
  std::vector<double> costs_;
  std::vector<double> mean_, std_;          // CEM's sampling distribution
  std::vector<sim::MeasuredState> firsts_;  // per candidate
  sim::MeasuredState predicted_;
  mutable std::atomic<int> physics_resets_{0};  // counted by the rollouts
};

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_SAMPLING_SAMPLING_PLANNER_H_
