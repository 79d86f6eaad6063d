// Derivative-free tuning (NLopt BOBYQA or COBYLA) of the gait parameters
// the NLP holds fixed (cycle period, squeeze depth, where the thumb's and
// fingers' holds begin), maximizing the lid speed actually achieved when
// the optimized gait is tracked in MuJoCo: a non-differentiable objective.
#ifndef T2M_OPTIMIZATION_TUNING_GAIT_TUNER_H_
#define T2M_OPTIMIZATION_TUNING_GAIT_TUNER_H_

#include <string>
#include <vector>

#include "optimization/gait/gait_params.h"
#include "optimization/gait/gait_trajectory.h"
#include "sim/eval/evaluator.h"
#include "sim/task/env_params.h"

namespace t2m::optimization {

struct GaitTuningParams {
  std::string algorithm = "bobyqa";  // bobyqa | cobyla
  int max_evaluations = 16;
  int agents = 4;     // env rollouts per evaluation
  int steps = 300;    // policy steps per rollout (5 s)
  uint64_t seed = 7;  // rollout seeds (the same for every candidate)
  double min_period = 0.45, max_period = 1.2;         // s
  double min_squeeze = -0.007, max_squeeze = -0.002;  // m
  double min_offset = -0.35, max_offset = 0.05;       // rad, thumb and fingers
  // Score each candidate by the MPC tracking it (replanning from the lid's
  // angle every cycle) instead of the open-loop gait.
  bool closed_loop = false;
};

struct TuningTrial {
  double period = 0, squeeze = 0, thumb_offset = 0, finger_offset = 0;
  bool solved = false;  // the NLP converged for these parameters
  double speed = 0;     // rad/s, mean over rollouts (0 if not solved)
};

struct TuningResult {
  GaitNlpParams best;
  double best_speed = 0;  // rad/s
  std::vector<TuningTrial> trials;
  std::string stop_reason;
};

// `env` gives the scene and the randomization the gait is tracked under.
TuningResult TuneGait(const sim::EnvAssembly& env, const GaitSchedule& gait,
                      const GaitNlpParams& start,
                      const GaitTuningParams& tuning);

// Mean lid speed (rad/s) of the gait tracked in `agents` rollouts.
double TrackedLidSpeed(const sim::EnvAssembly& env, const GaitTrajectory& gait,
                       int agents, int steps, uint64_t seed);
// The same for any controller (e.g. the MPC).
double TrackedLidSpeed(const sim::EnvAssembly& env,
                       const sim::ControllerFactory& factory, int agents,
                       int steps, uint64_t seed);

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_TUNING_GAIT_TUNER_H_
