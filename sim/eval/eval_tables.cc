#include "sim/eval/eval_tables.h"

#include <cstdio>

namespace t2m::sim {

std::string FormatPaperTable(
    const std::vector<std::string>& methods,
    const std::vector<std::vector<EvalResult>>& results) {
  std::string out;
  if (results.empty()) return out;
  // Which task: a figure means nothing without it.
  std::string versions;
  for (const auto& method : results)
    for (const EvalResult& r : method) {
      const std::string v = "v" + std::to_string(r.task_version);
      if (versions.find(v) == std::string::npos)
        versions += (versions.empty() ? "" : ", ") + v;
    }
  out += "Task " + versions +
         "; RS as the paper's rot_score (rad/step, each step's lid angle "
         "change clamped to ±0.02 rad) with the unclamped rad/s beside it; "
         "RT mean ± std across agents (completed/agents).\n\n";
  std::string header = "| method |", rule = "|---|";
  for (const char* metric : {"RS", "RT [s/rev]", "SR"}) {
    for (const auto& shape : results[0]) {
      header += " " + std::string(metric) + " " + shape.label + " |";
      rule += "---|";
    }
    header += " " + std::string(metric) + " avg |";
    rule += "---|";
  }
  out += header + "\n" + rule + "\n";
  for (size_t m = 0; m < methods.size(); ++m) {
    out += "| " + methods[m] + " |";
    for (int metric = 0; metric < 3; ++metric) {
      MetricSummary avg;
      int shapes = 0;
      for (const auto& r : results[m]) {
        const MetricSummary& s = metric == 0   ? r.rot_score
                                 : metric == 1 ? r.rt
                                               : r.sr;
        out += " " + FormatMetric(s, metric == 0 ? 4 : 2, metric == 1);
        if (metric == 0 && r.policy_dt > 0) {  // and per second
          char per_s[32];
          std::snprintf(per_s, sizeof(per_s), " (%.2f rad/s)", r.RsPerSecond());
          out += per_s;
        }
        out += " |";
        if (s.count > 0) {
          avg.mean += s.mean;
          avg.std += s.std;
          ++shapes;
        }
      }
      // The average is over the shapes that have a value (RT: where some
      // agent completed a revolution); its "std" is the mean of the stds.
      if (shapes > 0) {
        avg.mean /= shapes;
        avg.std /= shapes;
        avg.count = shapes;
      }
      // RT's average says over how many shapes it is ("(1/3)").
      avg.of = static_cast<int>(results[m].size());
      out += " " +
             FormatMetric(avg, metric == 0 ? 4 : 2,
                          metric == 1 && shapes < avg.of) +
             " |";
    }
    out += "\n";
  }
  return out;
}

std::string FormatEvalCsv(const std::vector<std::string>& methods,
                          const std::vector<std::vector<EvalResult>>& results) {
  std::string out =
      "method,shape,agents,rs_mean,rs_std,rt_mean,rt_std,rt_count,sr_mean,"
      "rs_per_s,rot_score_mean,rot_score_std,task_version,steps\n";
  // rt_* are over the rt_count agents that completed a revolution (empty
  // when none did); rs_* are rad per policy step unclamped, rs_per_s rad/s;
  // rot_score_* the paper's RS (clamped per step, rad/step).
  std::string line;
  for (size_t m = 0; m < methods.size(); ++m)
    for (const auto& r : results[m]) {
      char rt[64] = ",";
      if (r.rt.count > 0)
        std::snprintf(rt, sizeof(rt), "%.4f,%.4f", r.rt.mean, r.rt.std);
      char numbers[256];
      std::snprintf(numbers, sizeof(numbers),
                    ",%zu,%.6f,%.6f,%s,%d,%.4f,%.4f,%.6f,%.6f,%d,%d\n",
                    r.agents.size(), r.rs.mean, r.rs.std, rt, r.rt.count,
                    r.sr.mean, r.RsPerSecond(), r.rot_score.mean,
                    r.rot_score.std, r.task_version, r.steps);
      // Names of any length (no fixed buffer truncates a row).
      line = methods[m] + "," + r.label + numbers;
      out += line;
    }
  return out;
}

std::string FormatTraceCsv(const std::vector<EvalResult>& results) {
  std::string out = "shape,agent,step,time_s,lid_rotation\n";
  char line[160];
  for (const EvalResult& r : results)
    for (size_t a = 0; a < r.agents.size(); ++a) {
      const std::vector<double>& trace = r.agents[a].lid_rotation;
      for (size_t t = 0; t < trace.size(); ++t) {
        std::snprintf(line, sizeof(line), "%s,%zu,%zu,%.4f,%.6f\n",
                      r.label.c_str(), a, t + 1, (t + 1) * r.policy_dt,
                      trace[t]);
        out += line;
      }
    }
  return out;
}

}  // namespace t2m::sim
