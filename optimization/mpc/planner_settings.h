// `--planner-set key=value` applied to a planner's parameter struct through
// its config fields (ranges, units and help in one table), shared by the
// sampling and the receding MPC.
#ifndef T2M_OPTIMIZATION_MPC_PLANNER_SETTINGS_H_
#define T2M_OPTIMIZATION_MPC_PLANNER_SETTINGS_H_

#include <stdexcept>
#include <string>
#include <vector>

#include "common/config_fields.h"

namespace t2m::optimization {

// Each "key=value" of `settings` onto `params`, then the fields' ranges;
// throws std::invalid_argument naming the setting.
template <typename Params>
void ApplyPlannerSettings(const common::ConfigFields<Params>& fields,
                          const std::vector<std::string>& settings,
                          Params& params) {
  for (const std::string& s : settings) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--planner-set '" + s +
                                  "': expected key=value");
    fields.bindings().Apply(params, s.substr(0, eq),
                            common::LoadYaml(s.substr(eq + 1), "--planner-set"),
                            "--planner-set");
  }
  try {
    fields.Validate(params);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--planner-set: ") + e.what());
  }
}

}  // namespace t2m::optimization

#endif  // T2M_OPTIMIZATION_MPC_PLANNER_SETTINGS_H_
