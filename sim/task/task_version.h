// Task versions: which physics, noise and sensing a config's defaults are.
// v1 is the task every policy before 2026-12-19 trained on (60 Hz policy,
// a light lid, small noise, distance tactile); v2 is the paper's task as the
// baseline code it builds on has it (Lin et al., twisting-lids). A config
// says `task: {version: 2}`; its other keys apply over that version's
// defaults. A config without the key is v1, so old policies keep their task.
#ifndef T2M_SIM_TASK_TASK_VERSION_H_
#define T2M_SIM_TASK_TASK_VERSION_H_

#include <string>
#include <vector>

namespace t2m::sim {

inline constexpr int kFirstTaskVersion = 1;
inline constexpr int kLatestTaskVersion = 2;

// One default a task version sets over EnvParams{}: the key, its value as
// config text and where the value comes from.
struct TaskDefault {
  std::string key, value, source;
};

// The defaults of `version` beyond v1's ({} for v1); throws
// std::invalid_argument naming the known versions for any other.
const std::vector<TaskDefault>& TaskVersionDefaults(int version);

// docs/config.md's section on task versions: a table of v2's defaults.
std::string TaskVersionReference();

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_TASK_VERSION_H_
