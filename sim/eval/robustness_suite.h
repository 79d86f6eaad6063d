// The robustness evaluation (`eval --suite FILE`): named bands of physics
// and sensing, in-distribution and beyond the training ranges, each a list
// of config overrides applied over the controller's own env; the bands are
// data (configs/robustness/*.yaml). One evaluation per band and lid, then a
// table of SR, RS and RT per band and the fraction of bands with SR >= 0.5.
#ifndef T2M_SIM_EVAL_ROBUSTNESS_SUITE_H_
#define T2M_SIM_EVAL_ROBUSTNESS_SUITE_H_

#include <string>
#include <vector>

#include "sim/eval/evaluator.h"

namespace t2m::sim {

struct RobustnessBand {
  std::string name;                    // "lid friction x5"
  std::string description;             // one line: what and why
  std::vector<std::string> overrides;  // "key=value", as --set takes them
  bool in_distribution = false;        // within the training ranges
};

// A YAML file `bands: [{name, description, set: [...], in_distribution}]`.
// Throws std::invalid_argument "<file>: band <i> (<name>): ..." for a
// missing name, a duplicate name, an override without '=' or an unknown
// key; every band is checked (each override is parsed against the defaults)
// before the first evaluation.
std::vector<RobustnessBand> ParseRobustnessSuite(const std::string& yaml,
                                                 const std::string& source);
std::vector<RobustnessBand> LoadRobustnessSuite(const std::string& path);

struct BandResult {
  RobustnessBand band;
  EvalResult result;
};

// Markdown: band | SR | RS rad/step | RS rad/s | RT s (n/N) | RT std across
// agents, then the fraction of bands with SR >= 0.5. `policy_dt` turns RS
// per step into per second.
std::string FormatRobustnessTable(const std::vector<BandResult>& results,
                                  double policy_dt);
// CSV: band,in_distribution,shape,sr,rs,rs_per_s,rt,rt_std,rt_count,agents
std::string FormatRobustnessCsv(const std::vector<BandResult>& results,
                                double policy_dt);
// Fraction of `results` with SR >= threshold.
double FractionAtLeast(const std::vector<BandResult>& results,
                       double threshold);

}  // namespace t2m::sim

#endif  // T2M_SIM_EVAL_ROBUSTNESS_SUITE_H_
