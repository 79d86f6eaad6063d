// `tac2motion report RUN_FOLDER [--out FILE]`: the run's HTML page
// (apps/report/run_report.h), written atomically (default RUN/report.html).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/report/run_report.h"
#include "apps/run_folder.h"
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
    const std::string path = out->empty() ? *folder + "/report.html" : *out;
    std::vector<NamedPath> inputs = RunOwnFiles(*folder);
    for (const std::string& table : extras->tables)
      inputs.push_back({"--table", table});
    for (const std::string& run : extras->seed_runs)
      for (const NamedPath& file : RunOwnFiles(run))
        inputs.push_back({"--seeds " + run + ": " + file.flag, file.path});
    CheckOutputs({{"--out", path}}, inputs);
    ReportSummary summary;
    const std::string html = BuildRunReport(*folder, *extras, &summary);
    common::WriteFileAtomically(path, html);
    if (summary.damaged_rows > 0)
      std::fprintf(stderr,
                   "report: %s/metrics.csv has %d damaged row(s), first at "
                   "line %d: drawn as gaps (the page says so)\n",
                   folder->c_str(), summary.damaged_rows,
                   summary.first_damaged_line);
    std::printf("wrote %s: %d figures, %d tables (open it in a browser)\n",
                path.c_str(), summary.charts, summary.tables);
  });
}

}  // namespace t2m::apps
