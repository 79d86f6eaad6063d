// The run folder of `tac2motion train`, guarded so that no run is lost:
//  - a lock (flock on <out>/.lock, released when the process ends, even by
//    kill -9) so that two trainers never write one folder; the second one
//    fails with one line naming the holder's PID;
//  - an existing run is never replaced unless --resume continues it or
//    --force discards it;
//  - leftover temporaries of a crashed writer (*.tmp.<pid>) are removed.
#ifndef T2M_APPS_RUN_FOLDER_H_
#define T2M_APPS_RUN_FOLDER_H_

#include <string>
#include <vector>

#include "apps/output_paths.h"

namespace t2m::apps {

class RunFolder {
 public:
  // Creates `path` if needed and takes its lock; throws std::runtime_error
  // with one line when it is held, or when the folder holds a run and
  // neither `resume` nor `force` is set, or when `resume` finds no run.
  RunFolder(const std::string& path, bool resume, bool force);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  const std::string& path() const { return path_; }
  std::string File(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
  int lock_fd_ = -1;
};

// The files `train` writes in a run folder that exist in `folder`
// (config.yaml, metrics.csv, policy.pt, checkpoint.pt, machine.txt, the
// policies/ snapshots), named for CheckOutputs: no other command's output
// may replace them. Empty if `folder` is not a folder.
std::vector<NamedPath> RunOwnFiles(const std::string& folder);

// The first key (dotted, e.g. "reward.variant" or "ppo.num_envs") where two
// train configs (YAML texts) differ in a way that changes the experiment, or
// "" when they agree. Keys that only extend or schedule a run
// (ppo.total_steps, ppo.checkpoint_every, ppo.threads, ppo.torch_threads)
// may differ.
std::string FirstExperimentDifference(const std::string& saved_yaml,
                                      const std::string& new_yaml);

// `text` with the --set overrides written into it, so that the config a run
// saves reproduces the run by itself.
std::string ConfigWithOverrides(const std::string& text,
                                const std::vector<std::string>& overrides);

}  // namespace t2m::apps

#endif  // T2M_APPS_RUN_FOLDER_H_
