// `tac2motion report RUN_FOLDER [--out FILE]`: the run's HTML page
// (apps/report/run_report.h), written atomically (default RUN/report.html).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/report/run_report.h"
#include "common/atomic_file.h"

namespace t2m::apps {

void RegisterReportCommands(CLI::App& app) {
  auto folder = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto extras = std::make_shared<ReportExtras>();
  CLI::App* report = app.add_subcommand(
      "report", "one self-contained HTML page of a training run");
  report->add_option("run", *folder, "run folder (train --out)")->required();
  report->add_option("--out", *out, "HTML file (default: RUN/report.html)");
  report->add_option("--table", extras->tables,
                     "another CSV to show, e.g. a sim2sim.csv (repeatable)");
  report->add_option("--seeds", extras->seed_runs,
                     "the same experiment's other seeds (run folders): "
                     "their curves beside this run's (repeatable)");
  report->callback([folder, out, extras] {
    ReportSummary summary;
    const std::string html = BuildRunReport(*folder, *extras, &summary);
    const std::string path = out->empty() ? *folder + "/report.html" : *out;
    common::WriteFileAtomically(path, html);
    std::printf("wrote %s: %d figures, %d tables (open it in a browser)\n",
                path.c_str(), summary.charts, summary.tables);
  });
}

}  // namespace t2m::apps
