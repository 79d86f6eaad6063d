// The paper's metrics (method.md, "Metrics") as pure functions over lid-angle
// traces, so they can be tested on constructed traces:
//   RS as the paper computes it (the baseline code's rot_score): each policy
//       step's lid angle change clamped to ±kRotScoreClamp, summed, ÷ the
//       evaluation's steps; it saturates at 0.02 rad/step (1.2 rad/s at
//       60 Hz), which is why the paper's RS and RT disagree.
//   RS unclamped per agent: its lid rotation over the whole evaluation ÷ the
//       evaluation's steps (an agent that ended early adds no rotation after
//       it ended, so a jittery agent stopped by ρ after a few steps does not
//       get a large RS); reported as the mean over every agent.
//   RT  time to complete the first full revolution (s), averaged over the
//       agents that completed one, printed with their count ("1.64 (97/100)").
//   SR  fraction of agents whose first revolution came within the shape's
//       limit (cylinder 2.5 s, square 5.0 s, hexagon 3.5 s).
#ifndef T2M_SIM_EVAL_ROTATION_METRICS_H_
#define T2M_SIM_EVAL_ROTATION_METRICS_H_

#include <string>
#include <vector>

#include "sim/scene/scene_params.h"

namespace t2m::sim {

// rad per policy step: rot_score's clamp (twisting-lids' rewarder).
inline constexpr double kRotScoreClamp = 0.02;

// s: the paper's success limit for one full revolution of `shape`.
double SuccessTimeLimit(LidShape shape);

// SR's criterion, shared by the evaluator and the trainer's success column:
// the first revolution (s; < 0 if none) came within `limit` (s).
bool RevolvedWithinLimit(double first_revolution_time, double limit);

// One agent's cumulative lid rotation (rad) after each policy step it ran:
// rotation[t] is the rotation after step t + 1. An agent that terminated
// early has fewer entries than the evaluation's steps.
struct RotationTrace {
  std::vector<double> rotation;
};

struct AgentRotation {
  double rs = 0;                      // rad/step over the evaluation length
  double rot_score = 0;               // rad/step, each step's Δ clamped
  double rotation = 0;                // rad, at the end of the trace
  int steps = 0;                      // steps the agent ran
  double first_revolution_time = -1;  // s, -1 if it never reached 2π
  bool success = false;               // first revolution within the limit
};

// `evaluation_steps` ≥ 1 is the evaluation's length; `dt` the policy step (s);
// `success_limit` the shape's limit (s). Throws std::invalid_argument on a
// trace longer than the evaluation or non-positive arguments.
AgentRotation MeasureAgent(const RotationTrace& trace, int evaluation_steps,
                           double dt, double success_limit);

struct MetricSummary {
  double mean = 0, std = 0;  // population std
  int count = 0;             // values summarized
  int of = 0;                // agents considered (RT: count of `of` completed)
};

struct RotationSummary {
  MetricSummary rs, rt, sr, rot_score;
};

MetricSummary Summarize(const std::vector<double>& values);
RotationSummary SummarizeAgents(const std::vector<AgentRotation>& agents);

// "1.64 ± 0.12 (97/100)" for RT, "–" where no agent completed a revolution;
// "0.0637 ± 0.0041" otherwise ("n/a" when empty).
std::string FormatMetric(const MetricSummary& m, int digits,
                         bool with_count = false);

}  // namespace t2m::sim

#endif  // T2M_SIM_EVAL_ROTATION_METRICS_H_
