#include "apps/report/run_report.h"

#include <sys/utsname.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "apps/report/svg_chart.h"
#include "common/csv_table.h"
#include "common/input_file.h"
#include "common/xml_escape.h"

namespace t2m::apps {
namespace fs = std::filesystem;
namespace {

constexpr const char* kStyle =
    "body{font-family:sans-serif;margin:24px;max-width:1480px;color:#222}"
    "h1{font-size:22px}h2{font-size:18px;margin-top:28px}"
    ".charts{display:flex;flex-wrap:wrap;gap:10px}"
    "svg.chart{border:1px solid #ddd;background:#fff}"
    ".title{font-size:13px;font-weight:bold}.tick{font-size:10px;fill:#555}"
    ".axis{font-size:11px}.legend{font-size:11px}"
    "table{border-collapse:collapse;font-size:12px;margin-bottom:14px}"
    "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}"
    "pre{background:#f6f6f6;padding:8px;font-size:12px;overflow:auto}";

std::string FirstLineOf(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) {
      const size_t colon = line.find(':');
      std::string value = line.substr(colon + 1);
      value.erase(0, value.find_first_not_of(" \t"));
      return value;
    }
  return "";
}

// The curves of metrics.csv against env_steps.
struct Curves {
  const common::CsvTable& t;
  std::vector<double> x;
  explicit Curves(const common::CsvTable& table) : t(table) {
    const int c = t.Column("env_steps");
    x = c >= 0 ? t.Numbers(c) : std::vector<double>();
    if (c < 0)
      for (size_t i = 0; i < t.rows.size(); ++i) x.push_back(double(i + 1));
  }
  std::vector<double> Get(const std::string& name) const {
    const int c = t.Column(name);
    return c >= 0 ? t.Numbers(c) : std::vector<double>();
  }
  bool Any(const std::vector<double>& y) const {
    return std::any_of(y.begin(), y.end(),
                       [](double v) { return std::isfinite(v) && v != 0; });
  }
  // The share of finished episodes that revolved, per iteration.
  std::vector<double> Success() const {
    std::vector<double> success;
    const std::vector<double> done = Get("episodes_done"),
                              revolved = Get("episodes_revolved");
    for (size_t i = 0; i < done.size() && i < revolved.size(); ++i)
      success.push_back(done[i] > 0 ? revolved[i] / done[i] : NAN);
    return success;
  }
  std::string Chart(const std::string& title, const std::string& y_label,
                    const std::vector<std::string>& columns) const {
    ChartSpec spec{title, "env steps", y_label, {}};
    for (const std::string& c : columns)
      if (std::vector<double> y = Get(c); Any(y))
        spec.series.push_back({c, x, std::move(y)});
    return spec.series.empty() ? "" : SvgLineChart(spec);
  }
};

common::CsvTable ReadTrainingLog(const std::string& run_folder) {
  std::error_code ec;
  if (!fs::is_directory(run_folder, ec))
    throw std::invalid_argument("report: '" + run_folder +
                                "' is not a run folder");
  const std::string metrics_path =
      (fs::path(run_folder) / "metrics.csv").string();
  if (!fs::exists(metrics_path, ec))
    throw std::invalid_argument("report: '" + run_folder +
                                "' holds no metrics.csv (not a training run)");
  return common::ReadCsvFile(metrics_path, "training log");
}

// RS and success of this run and its other seeds, one line per seed,
// labelled with the seed folder's name (s1, s2, ...).
std::vector<std::string> SeedCharts(const fs::path& folder, const Curves& own,
                                    const std::vector<std::string>& seeds) {
  std::vector<common::CsvTable> logs;
  logs.reserve(seeds.size());
  for (const std::string& seed : seeds) logs.push_back(ReadTrainingLog(seed));
  ChartSpec rs{"RS across seeds (batch)", "env steps", "RS rad/step", {}};
  ChartSpec success{"Success across seeds", "env steps", "share", {}};
  auto add = [&](const std::string& label, const Curves& c) {
    rs.series.push_back({label, c.x, c.Get("rs")});
    success.series.push_back({label, c.x, c.Success()});
  };
  add(folder.filename().string() + " (this run)", own);
  for (size_t i = 0; i < seeds.size(); ++i)
    add(fs::path(seeds[i]).filename().string(), Curves(logs[i]));
  return {SvgLineChart(rs), SvgLineChart(success)};
}

std::string TableHtml(const common::CsvTable& t) {
  std::string html = "<table><tr>";
  for (const std::string& h : t.header)
    html += "<th>" + common::XmlEscape(h) + "</th>";
  html += "</tr>";
  for (const auto& row : t.rows) {
    html += "<tr>";
    for (const std::string& cell : row)
      html += "<td>" + common::XmlEscape(cell) + "</td>";
    html += "</tr>";
  }
  return html + "</table>";
}

}  // namespace

std::string DescribeMachine() {
  std::string cpu = FirstLineOf("/proc/cpuinfo", "model name");
  std::string memory = FirstLineOf("/proc/meminfo", "MemTotal");
  utsname name{};
  uname(&name);
  return "cpu: " + (cpu.empty() ? std::string("unknown") : cpu) +
         "\ncores: " + std::to_string(std::thread::hardware_concurrency()) +
         "\nmemory: " + memory + "\nkernel: " + name.sysname + " " +
         name.release + " " + name.machine + "\n";
}

std::string BuildRunReport(const std::string& run_folder,
                           const ReportExtras& extras, ReportSummary* summary) {
  const fs::path folder(run_folder);
  std::error_code ec;
  const common::CsvTable metrics = ReadTrainingLog(run_folder);
  ReportSummary counts;
  for (size_t r = 0; r < metrics.rows.size(); ++r)
    for (const std::string& cell : metrics.rows[r]) {
      char* end = nullptr;
      std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end == '\0') continue;
      if (counts.damaged_rows++ == 0)
        counts.first_damaged_line = static_cast<int>(r) + 2;  // + header
      break;
    }
  const Curves curves(metrics);
  const std::vector<double> success = curves.Success();

  std::vector<std::string> figures = {
      curves.Chart("Episode return", "return (EMA)", {"episode_return"}),
      curves.Chart("Mean reward per step", "reward", {"mean_reward"}),
      curves.Chart("Rotation speed (batch)", "RS rad/step", {"rs"})};
  if (!success.empty() && curves.Any(success))
    figures.push_back(SvgLineChart({"Success (finished episodes that revolved)",
                                    "env steps",
                                    "share",
                                    {{"success", curves.x, success}}}));
  for (const std::string& h : metrics.header)
    if (h.rfind("r_", 0) == 0)
      figures.push_back(curves.Chart("Reward term " + h.substr(2),
                                     "weighted, per step", {h}));
  figures.push_back(
      curves.Chart("Losses", "loss", {"actor_loss", "critic_loss", "bc_loss"}));
  figures.push_back(curves.Chart("Entropy and KL", "nats", {"entropy", "kl"}));
  figures.push_back(
      curves.Chart("Throughput", "per second", {"steps_per_s", "sim_s_per_s"}));
  if (!extras.seed_runs.empty()) {
    std::vector<std::string> seeds =
        SeedCharts(folder, curves, extras.seed_runs);
    figures.insert(figures.end(), seeds.begin(), seeds.end());
  }

  std::string html =
      "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>tac2motion "
      "run " +
      common::XmlEscape(folder.filename().string()) + "</title><style>" +
      kStyle + "</style></head><body><h1>tac2motion run: " +
      common::XmlEscape(fs::absolute(folder).string()) + "</h1>";

  // Summary: progress, wall-clock, machine.
  html += "<h2>Run</h2><table>";
  auto row = [&](const std::string& k, const std::string& v) {
    html += "<tr><th>" + common::XmlEscape(k) +
            "</th><td style=\"text-align:left\">" + common::XmlEscape(v) +
            "</td></tr>";
  };
  if (!metrics.rows.empty()) {
    const auto& last = metrics.rows.back();
    for (const char* key : {"iteration", "env_steps", "wall_s"})
      if (int c = metrics.Column(key); c >= 0) row(key, last[c]);
  }
  row("iterations logged", std::to_string(metrics.rows.size()));
  const std::string machine_path = (folder / "machine.txt").string();
  row("machine", fs::exists(machine_path, ec)
                     ? common::ReadInputFile(machine_path, "machine record")
                     : "not recorded (a run from before machine.txt)");
  html += "</table>";

  html += "<h2>Training curves</h2>";
  if (counts.damaged_rows > 0)
    html += "<p class=\"warning\">metrics.csv has " +
            std::to_string(counts.damaged_rows) +
            " damaged row(s) (first at line " +
            std::to_string(counts.first_damaged_line) +
            "): a cell that is not a number, drawn as a gap.</p>";
  html += "<div class=\"charts\">";
  for (const std::string& f : figures)
    if (!f.empty()) {
      html += f;
      ++counts.charts;
    }
  html += "</div>";

  // Every other CSV: the eval, robustness and sim2sim tables.
  std::vector<fs::path> csvs;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".csv" &&
        entry.path().filename() != "metrics.csv")
      csvs.push_back(entry.path());
  std::sort(csvs.begin(), csvs.end());
  for (const std::string& extra : extras.tables) csvs.emplace_back(extra);
  if (!csvs.empty()) html += "<h2>Evaluations</h2>";
  for (const fs::path& p : csvs) {
    const bool own = p.parent_path() == folder;
    html += "<h3>" +
            common::XmlEscape(own ? p.filename().string() : p.string()) +
            "</h3>";
    html += TableHtml(common::ReadCsvFile(p.string(), "table"));
    ++counts.tables;
  }

  const std::string config_path = (folder / "config.yaml").string();
  if (fs::exists(config_path, ec))
    html += "<h2>Config</h2><pre>" +
            common::XmlEscape(common::ReadInputFile(config_path, "config")) +
            "</pre>";
  // For headless checks (tests/apps/report_render_test.sh): the browser
  // marks how many figures it laid out with a drawn line; reading the page
  // does not need it.
  html +=
      "<script>window.addEventListener('load',()=>{const c=[...document."
      "querySelectorAll('svg.chart')];const d=c.filter(s=>s.getBoundingClient"
      "Rect().width>0&&[...s.querySelectorAll('polyline')].some(p=>p."
      "getTotalLength()>0));document.body.setAttribute('data-drawn',d.length+"
      "'/'+c.length);});</script>";
  html += "</body></html>\n";
  if (summary) *summary = counts;
  return html;
}

}  // namespace t2m::apps
