// Task versions: which physics, noise, sensing and timing a config's
// defaults are. Each version is one data file, sim/task/versions/vN.yaml
// (its values with their sources), compiled into the library: a new version
// is a new file (plus its configs), no code. v1 is the task every policy
// before 2026-12-19 trained on (60 Hz, a light lid, small noise, distance
// tactile; EnvParams{}); v2 the 10 Hz robot-rate task of the baseline code;
// v3 the paper's simulation (60 Hz, the appendix's three randomizations).
// A config says `task: {version: 3}`; its other keys apply over that
// version's defaults. A config without the key is v1, so old policies keep
// their task.
#ifndef T2M_SIM_TASK_TASK_VERSION_H_
#define T2M_SIM_TASK_TASK_VERSION_H_

#include <string>
#include <vector>

namespace t2m::sim {

inline constexpr int kFirstTaskVersion = 1;

// One default a task version sets over EnvParams{}: the key, its value as
// config text and where the value comes from.
struct TaskDefault {
  std::string key, value, source;
};

struct TaskVersion {
  int version = 1;
  int base = 0;      // the version whose defaults this one applies over
  std::string name;  // one line, for tables and `policy info`
  std::vector<TaskDefault> own;  // this file's defaults only
};

// Every version, v1 first, from the compiled-in data files (validated once:
// consecutive numbers, bases that exist, keys that are env keys is the
// test's job).
const std::vector<TaskVersion>& TaskVersions();
int LatestTaskVersion();

// The defaults of `version` over v1's, its bases' first ({} for v1); throws
// std::invalid_argument naming the known versions for any other.
const std::vector<TaskDefault>& TaskVersionDefaults(int version);

// docs/config.md's section on task versions: a table per version.
std::string TaskVersionReference();

// Parses one version's data file (for the loader and its tests); throws
// std::invalid_argument naming `source` on a malformed file.
TaskVersion ParseTaskVersion(const std::string& yaml_text,
                             const std::string& source);

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_TASK_VERSION_H_
