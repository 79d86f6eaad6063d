#include "optimization/tuning/gait_tuner.h"

#include <nlopt.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>

#include "optimization/gait/gait_nlp.h"
#include "optimization/gait/gait_trajectory.h"
#include "optimization/mpc/mpc_controller.h"
#include "optimization/tracking/gait_controller.h"
#include "sim/eval/evaluator.h"

namespace t2m::optimization {
namespace {

constexpr int kDims = 4;  // period, squeeze, thumb offset, finger offset

struct TuningContext {
  const sim::EnvAssembly* env;
  const GaitSchedule* gait;
  GaitNlpParams base;
  GaitTuningParams tuning;
  TuningResult* result;
};

GaitNlpParams ParamsAt(const TuningContext& c, const double* u) {
  // u ∈ [0, 1]^4 maps linearly onto the tuning box.
  const GaitTuningParams& t = c.tuning;
  GaitNlpParams p = c.base;
  p.period = t.min_period + u[0] * (t.max_period - t.min_period);
  p.squeeze = t.min_squeeze + u[1] * (t.max_squeeze - t.min_squeeze);
  p.thumb_angle_offset = t.min_offset + u[2] * (t.max_offset - t.min_offset);
  p.finger_angle_offset = t.min_offset + u[3] * (t.max_offset - t.min_offset);
  return p;
}

// NLopt's C callback: nothing may throw through it.
double Objective(unsigned, const double* u, double*, void* data) {
  auto& c = *static_cast<TuningContext*>(data);
  TuningTrial trial;
  try {
    const GaitNlpParams p = ParamsAt(c, u);
    trial.period = p.period;
    trial.squeeze = p.squeeze;
    trial.thumb_offset = p.thumb_angle_offset;
    trial.finger_offset = p.finger_angle_offset;
    GaitSolver solver(c.env->scene(), *c.gait, p);
    const GaitSolveResult solved = solver.Solve();
    trial.solved = solved.ok();
    if (trial.solved && c.tuning.closed_loop) {
      const sim::JointValues& pregrasp = c.env->pregrasp();
      auto scene = c.env->shared_scene();
      const GaitWarmStart& warm = solver.last_solution();
      const GaitTrajectory& plan = solved.trajectory;
      trial.speed = TrackedLidSpeed(
          *c.env,
          [&] {
            return std::make_unique<MpcController>(scene, plan, warm, pregrasp);
          },
          c.tuning.agents, c.tuning.steps, c.tuning.seed);
    } else if (trial.solved) {
      trial.speed = TrackedLidSpeed(*c.env, solved.trajectory, c.tuning.agents,
                                    c.tuning.steps, c.tuning.seed);
    }
    if (trial.speed > c.result->best_speed || c.result->trials.empty()) {
      c.result->best_speed = trial.speed;
      c.result->best = p;
    }
  } catch (const std::exception& e) {
    spdlog::warn("gait tuning: candidate failed: {}", e.what());
  }
  spdlog::info(
      "gait tuning {:2d}: period {:.3f} s, squeeze {:.1f} mm, thumb {:+.2f}, "
      "fingers {:+.2f} rad -> {} {:.3f} rad/s",
      c.result->trials.size() + 1, trial.period, 1e3 * trial.squeeze,
      trial.thumb_offset, trial.finger_offset,
      trial.solved ? "solved," : "NLP failed,", trial.speed);
  c.result->trials.push_back(trial);
  return trial.speed;
}

double Normalized(double v, double lo, double hi) {
  return std::clamp((v - lo) / (hi - lo), 0.0, 1.0);
}

}  // namespace

double TrackedLidSpeed(const sim::EnvAssembly& env,
                       const sim::ControllerFactory& factory, int agents,
                       int steps, uint64_t seed) {
  sim::EvalParams eval;
  eval.agents = agents;
  eval.steps = steps;
  eval.seed = seed;
  eval.threads = 1;
  const sim::EvalResult r = sim::Evaluate(env, factory, eval);
  return r.rs.mean / env.params().PolicyDt();
}

double TrackedLidSpeed(const sim::EnvAssembly& env, const GaitTrajectory& gait,
                       int agents, int steps, uint64_t seed) {
  const sim::JointValues& pregrasp = env.pregrasp();
  return TrackedLidSpeed(
      env,
      [&] {
        return std::make_unique<GaitController>(gait, pregrasp,
                                                AtOptimizedSpeed());
      },
      agents, steps, seed);
}

TuningResult TuneGait(const sim::EnvAssembly& env, const GaitSchedule& gait,
                      const GaitNlpParams& start,
                      const GaitTuningParams& tuning) {
  if (tuning.algorithm != "bobyqa" && tuning.algorithm != "cobyla")
    throw std::invalid_argument("gait tuning: algorithm '" + tuning.algorithm +
                                "': expected bobyqa or cobyla");
  if (tuning.max_evaluations < 1)
    throw std::invalid_argument("gait tuning: max_evaluations must be >= 1");
  TuningResult result;
  result.best = start;
  TuningContext context{&env, &gait, start, tuning, &result};
  nlopt_opt opt = nlopt_create(
      tuning.algorithm == "bobyqa" ? NLOPT_LN_BOBYQA : NLOPT_LN_COBYLA, kDims);
  if (!opt) throw std::runtime_error("gait tuning: nlopt_create failed");
  // RAII for the C handle.
  std::unique_ptr<nlopt_opt_s, void (*)(nlopt_opt)> guard(opt, nlopt_destroy);
  const double lower[kDims] = {0, 0, 0, 0}, upper[kDims] = {1, 1, 1, 1};
  nlopt_set_lower_bounds(opt, lower);
  nlopt_set_upper_bounds(opt, upper);
  nlopt_set_max_objective(opt, Objective, &context);
  nlopt_set_maxeval(opt, tuning.max_evaluations);
  nlopt_set_xtol_rel(opt, 1e-3);
  const double step[kDims] = {0.25, 0.25, 0.25, 0.25};
  nlopt_set_initial_step(opt, step);
  double u[kDims] = {
      Normalized(start.period, tuning.min_period, tuning.max_period),
      Normalized(start.squeeze, tuning.min_squeeze, tuning.max_squeeze),
      Normalized(start.thumb_angle_offset, tuning.min_offset,
                 tuning.max_offset),
      Normalized(start.finger_angle_offset, tuning.min_offset,
                 tuning.max_offset)};
  double best = 0;
  const nlopt_result status = nlopt_optimize(opt, u, &best);
  switch (status) {
    case NLOPT_MAXEVAL_REACHED:
      result.stop_reason = "evaluation budget";
      break;
    case NLOPT_XTOL_REACHED:
      result.stop_reason = "parameters converged";
      break;
    case NLOPT_FTOL_REACHED:
      result.stop_reason = "objective converged";
      break;
    default:
      result.stop_reason =
          status > 0 ? "converged" : "nlopt error " + std::to_string(status);
  }
  return result;
}

}  // namespace t2m::optimization
