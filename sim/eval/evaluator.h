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
#include "sim/sensing/tactile_encoder.h"
#include "sim/task/env_params.h"

namespace t2m::sim {

struct EvalParams {
  int agents = 100;
  int steps = 600;  // 10 s at 60 Hz
  uint64_t seed = 20240;
  int threads = 2;
};

struct AgentResult : AgentRotation {
  // Plausibility checks of how the lid was turned:
  double fingers_in_contact = 0;   // mean number of fingers with G_i > 0
  double deepest_penetration = 0;  // m, deepest hand-lid contact seen
};

struct EvalResult {
  std::string label;  // e.g. "cylinder"
  std::vector<AgentResult> agents;
  MetricSummary rs, rt, sr;
  MetricSummary fingers_in_contact, deepest_penetration;
};

using ControllerFactory = std::function<std::unique_ptr<Controller>()>;

// `encoder` must be the one params.tactile.encoder names (the policy was
// trained on its features).
EvalResult Evaluate(const EnvParams& params, const ControllerFactory& factory,
                    const EvalParams& eval,
                    std::shared_ptr<const TactileEncoder> encoder);

// The paper's table layout, one row per method: RS, RT, SR per shape and
// their average, as markdown ("mean ± std").
std::string FormatPaperTable(
    const std::vector<std::string>& methods,
    const std::vector<std::vector<EvalResult>>& results);
// One CSV row per (method, shape) with means, stds and counts.
std::string FormatEvalCsv(const std::vector<std::string>& methods,
                          const std::vector<std::vector<EvalResult>>& results);

}  // namespace t2m::sim

#endif  // T2M_SIM_EVAL_EVALUATOR_H_
