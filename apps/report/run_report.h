// `tac2motion report RUN`: one self-contained HTML page per run folder
// (inline SVG and CSS, no script needed to read it, viewable offline):
// the training curves of metrics.csv (return, RS, success, each reward
// term, losses, throughput), every other CSV of the folder as a table
// (eval.csv, robustness.csv, sim2sim.csv, ...), config.yaml, and the machine
// and wall-clock of the run.
#ifndef T2M_APPS_REPORT_RUN_REPORT_H_
#define T2M_APPS_REPORT_RUN_REPORT_H_

#include <string>
#include <vector>

namespace t2m::apps {

struct ReportSummary {
  int charts = 0;  // SVG figures on the page
  int tables = 0;  // CSV tables on the page
  // metrics.csv rows with a cell that is not a number (a damaged file):
  // drawn as gaps, counted here and named on the page.
  int damaged_rows = 0;
  int first_damaged_line = 0;  // 1-based line in metrics.csv, 0 = none
};

struct ReportExtras {
  // CSVs kept elsewhere (a sim2sim.csv of benchmarks/sim2sim.sh), shown
  // after the folder's own.
  std::vector<std::string> tables;
  // The same experiment's other seeds (run folders): their RS and success
  // curves drawn beside this run's, so one page shows the spread.
  std::vector<std::string> seed_runs;
};

// Throws std::invalid_argument naming the folder when it (or a seed run) is
// not a folder or holds no metrics.csv, and naming the file for an
// unreadable CSV.
std::string BuildRunReport(const std::string& run_folder,
                           const ReportExtras& extras = {},
                           ReportSummary* summary = nullptr);

// What train records of the machine (machine.txt): CPU model, cores,
// memory, kernel, from /proc and uname.
std::string DescribeMachine();

}  // namespace t2m::apps

#endif  // T2M_APPS_REPORT_RUN_REPORT_H_
