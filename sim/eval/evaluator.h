// The paper's evaluation (method.md, "Metrics") for any Controller: each of
// `agents` envs runs one episode of up to `steps` policy steps with the
// training randomization, from its own seed. RS, RT and SR are computed by
// rotation_metrics.h from each agent's lid-angle trace.
#ifndef T2M_SIM_EVAL_EVALUATOR_H_
#define T2M_SIM_EVAL_EVALUATOR_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/control/controller.h"
#include "sim/eval/rotation_metrics.h"
#include "sim/task/env_assembly.h"

namespace t2m::sim {

struct EvalParams {
  int agents = 100;
  // The evaluation's length: `steps` policy steps when > 0, else `seconds`
  // at the env's policy rate (10 s: the port's "600 steps # 10 s at 60 Hz").
  int steps = 0;
  double seconds = 10;
  uint64_t seed = 20240;
  int threads = 2;
  int StepsFor(const EnvParams& env) const {
    return steps > 0 ? steps : env.StepsIn(seconds);
  }
};

struct AgentResult : AgentRotation {
  // Plausibility checks of how the lid was turned:
  double fingers_in_contact = 0;     // mean number of fingers with G_i > 0
  double deepest_penetration = 0;    // m, deepest hand-lid contact seen
  std::vector<double> lid_rotation;  // rad after each policy step (--trace)
};

struct EvalResult {
  std::string label;  // e.g. "cylinder"
  std::vector<AgentResult> agents;
  MetricSummary rs, rt, sr;  // RS in rad per policy step, unclamped
  MetricSummary rot_score;   // the paper's RS (rad/step, clamped per step)
  int task_version = 1;      // of the env evaluated (every table says it)
  int steps = 0;             // policy steps per agent
  MetricSummary fingers_in_contact, deepest_penetration;
  double policy_dt = 0;  // s per policy step (RS ÷ policy_dt = rad/s)
  double RsPerSecond() const { return policy_dt > 0 ? rs.mean / policy_dt : 0; }
};

// Every agent's env comes from `env` (its scene, encoder and pre-grasp),
// one controller per agent from `factory`.
EvalResult Evaluate(const EnvAssembly& env, const ControllerFactory& factory,
                    const EvalParams& eval);

}  // namespace t2m::sim

#endif  // T2M_SIM_EVAL_EVALUATOR_H_
