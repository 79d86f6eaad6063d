// What `tac2motion train` writes while it runs: metrics.csv (one row per
// iteration, kept across --resume), machine.txt and a progress line a person
// can read (a bar on a terminal, one plain line per iteration in a pipe or a
// file).
#ifndef T2M_APPS_TRAINING_LOG_H_
#define T2M_APPS_TRAINING_LOG_H_

#include <deque>
#include <string>
#include <utility>

#include "rl/ppo_trainer.h"

namespace t2m::apps {

std::string CsvHeader(const rl::IterationStats& s);
// `wall_seconds`: training wall-clock since the run's first iteration,
// summed over resumed sessions (time-to-solve is read from it).
// sim_s_per_s: simulated seconds per wall second over all envs (policy
// steps/s × the policy step `policy_dt`), comparable across control rates.
std::string CsvRow(const rl::IterationStats& s, double wall_seconds,
                   double policy_dt);

struct KeptRows {
  std::string rows;        // data rows up to the checkpoint's iteration
  double last_wall_s = 0;  // their last wall_s (0: none or older file)
};
// Rows of an existing metrics.csv up to `iteration` (for --resume); a row
// that does not start with an iteration number is an error naming the file.
KeptRows KeepRowsUpTo(const std::string& path, long iteration);

// Appends this session's machine (DescribeMachine in apps/report) to the
// run's machine.txt (atomically): when it started, at which env step, the
// CPU it ran on. A resumed run lists each session's machine.
void RecordMachine(const std::string& path, long env_steps);

// Success of the episodes that finished in the last `window` iterations
// (the evaluator's SR criterion, with exploration noise).
class SuccessWindow {
 public:
  explicit SuccessWindow(int window = 10) : window_(window) {}
  void Add(const rl::IterationStats& s);
  // -1 while no episode has finished in the window.
  double Rate() const;

 private:
  int window_;
  std::deque<std::pair<double, double>> counts_;  // (done, revolved)
};

// `elapsed` s since this session started at `start_steps` (a resumed run's
// ETA is from its own rate, not from steps done before).
void PrintProgress(const rl::IterationStats& s, double success,
                   long start_steps, long total, double elapsed,
                   double policy_dt);

}  // namespace t2m::apps

#endif  // T2M_APPS_TRAINING_LOG_H_
