// The evaluator's results as tables: the paper's layout in markdown and a
// CSV row per (method, shape).
#ifndef T2M_SIM_EVAL_EVAL_TABLES_H_
#define T2M_SIM_EVAL_EVAL_TABLES_H_

#include <string>
#include <vector>

#include "sim/eval/evaluator.h"

namespace t2m::sim {

// The paper's table layout, one row per method: RS, RT, SR per shape and
// their average, as markdown ("mean ± std").
std::string FormatPaperTable(
    const std::vector<std::string>& methods,
    const std::vector<std::vector<EvalResult>>& results);
// One CSV row per (method, shape) with means, stds and counts.
std::string FormatEvalCsv(const std::vector<std::string>& methods,
                          const std::vector<std::vector<EvalResult>>& results);
// Every agent's lid rotation after each policy step, one row per step
// (shape,agent,step,time_s,lid_rotation): what deploy's --log traces over DDS.
std::string FormatTraceCsv(const std::vector<EvalResult>& results);

}  // namespace t2m::sim

#endif  // T2M_SIM_EVAL_EVAL_TABLES_H_
