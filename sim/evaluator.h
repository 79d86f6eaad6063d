// The paper's evaluation (method.md, "Metrics") for any Controller: each of
// `agents` envs runs one episode of up to `steps` policy steps with the
// training randomization, from its own seed.
//   RS  mean lid angle change per policy step (rad/step) over the steps run
//   RT  seconds per revolution, 2π·dt / RS, over agents with RS > 0
//   SR  fraction of agents that complete one revolution within the shape's
//       limit (cylinder 2.5 s, square 5.0 s, hexagon 3.5 s)
#ifndef T2M_SIM_EVALUATOR_H_
#define T2M_SIM_EVALUATOR_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/controller.h"
#include "sim/env_params.h"
#include "sim/tactile_encoder.h"

namespace t2m::sim {

double SuccessTimeLimit(LidShape shape);  // s

struct EvalParams {
  int agents = 100;
  int steps = 600;  // 10 s at 60 Hz
  uint64_t seed = 20240;
  int threads = 2;
};

struct AgentResult {
  double rs = 0;        // rad/step
  double rotation = 0;  // rad
  int steps = 0;
  double first_revolution_time = -1;  // s, -1 if none
  bool success = false;
  // Plausibility checks of how the lid was turned:
  double fingers_in_contact = 0;   // mean number of fingers with G_i > 0
  double deepest_penetration = 0;  // m, deepest hand-lid contact seen
};

struct MetricSummary {
  double mean = 0, std = 0;
  int count = 0;
};

struct EvalResult {
  std::string label;  // e.g. "cylinder"
  std::vector<AgentResult> agents;
  MetricSummary rs, rt, sr;
  MetricSummary fingers_in_contact, deepest_penetration;
};

using ControllerFactory = std::function<std::unique_ptr<Controller>()>;

// `encoder` defaults to the one named by params.tactile.encoder (built-ins).
EvalResult Evaluate(const EnvParams& params, const ControllerFactory& factory,
                    const EvalParams& eval,
                    std::shared_ptr<const TactileEncoder> encoder = nullptr);

// The paper's table layout, one row per method: RS, RT, SR per shape and
// their average, as markdown ("mean ± std").
std::string FormatPaperTable(
    const std::vector<std::string>& methods,
    const std::vector<std::vector<EvalResult>>& results);
// One CSV row per (method, shape) with means, stds and counts.
std::string FormatEvalCsv(const std::vector<std::string>& methods,
                          const std::vector<std::vector<EvalResult>>& results);

}  // namespace t2m::sim

#endif  // T2M_SIM_EVALUATOR_H_
