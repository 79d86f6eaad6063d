#include "sim/eval/robustness_suite.h"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/config_bindings.h"
#include "common/input_file.h"
#include "sim/task/env_config.h"

namespace t2m::sim {

std::vector<RobustnessBand> ParseRobustnessSuite(const std::string& yaml,
                                                 const std::string& source) {
  const YAML::Node root = common::LoadYaml(yaml, source);
  if (!root.IsMap() || !root["bands"] || !root["bands"].IsSequence())
    throw std::invalid_argument(source + ": expected a list under 'bands'");
  std::vector<RobustnessBand> bands;
  std::set<std::string> names;
  int i = 0;
  for (const YAML::Node& node : root["bands"]) {
    ++i;
    const std::string where = source + ": band " + std::to_string(i);
    RobustnessBand band;
    try {
      if (!node.IsMap() || !node["name"])
        throw std::invalid_argument("has no name");
      band.name = node["name"].as<std::string>();
      if (band.name.empty()) throw std::invalid_argument("has an empty name");
      if (band.name.find('"') != std::string::npos)
        throw std::invalid_argument("has a '\"' in its name");
      // One table row and one CSV line per band.
      for (char c : band.name)
        if (std::iscntrl(static_cast<unsigned char>(c)) || c == '|')
          throw std::invalid_argument(
              "has a control character or '|' in its name (a newline or a "
              "tab would break the table and the CSV)");
      if (node["description"])
        band.description = node["description"].as<std::string>();
      if (node["in_distribution"])
        band.in_distribution = node["in_distribution"].as<bool>();
      if (node["set"])
        band.overrides = node["set"].as<std::vector<std::string>>();
      for (const auto& item : node)
        if (const std::string key = item.first.as<std::string>();
            key != "name" && key != "description" && key != "set" &&
            key != "in_distribution")
          throw std::invalid_argument("unknown field '" + key + "'");
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(where +
                                  ": malformed (expected name, "
                                  "description, set: [key=value])");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + " " + e.what());
    }
    const std::string named = where + " (" + band.name + ")";
    if (!names.insert(band.name).second)
      throw std::invalid_argument(named + ": the name is used twice");
    try {  // every override is a key=value the env config takes, once
      std::set<std::string> keys;
      for (const std::string& assignment : band.overrides)
        if (!keys.insert(assignment.substr(0, assignment.find('='))).second)
          throw std::invalid_argument(
              "set: " + assignment.substr(0, assignment.find('=')) +
              " is given twice; keep one");
      ParseEnvConfig("", band.overrides, "set");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(named + ": " + e.what());
    }
    bands.push_back(band);
  }
  if (bands.empty()) throw std::invalid_argument(source + ": no bands");
  return bands;
}

std::vector<RobustnessBand> LoadRobustnessSuite(const std::string& path) {
  return ParseRobustnessSuite(common::ReadInputFile(path, "suite"), path);
}

double FractionAtLeast(const std::vector<BandResult>& results,
                       double threshold) {
  if (results.empty()) return 0;
  int passed = 0;
  for (const BandResult& r : results)
    if (r.result.sr.mean >= threshold) ++passed;
  return static_cast<double>(passed) / results.size();
}

std::string FormatRobustnessTable(const std::vector<BandResult>& results,
                                  double policy_dt) {
  std::string out =
      "| band | lid | in training | SR | RS rad/step | RS rad/s | RT s (n/N) "
      "| RT std across agents |\n|---|---|---|---|---|---|---|---|\n";
  char row[400];
  for (const BandResult& r : results) {
    const EvalResult& e = r.result;
    const std::string rt =
        e.rt.count > 0 ? FormatMetric(e.rt, 2, true) : std::string("–");
    // The name outside the buffer: a name of any length stays whole.
    std::snprintf(
        row, sizeof row, " | %s | %s | %.2f | %.4f | %.3f | %s | %.2f |\n",
        e.label.c_str(), r.band.in_distribution ? "yes" : "no", e.sr.mean,
        e.rs.mean, e.rs.mean / policy_dt, rt.c_str(), e.rt.std);
    out += "| " + r.band.name + row;
  }
  std::snprintf(
      row, sizeof row, "\nBands with SR >= 0.5: %.2f (%d bands x lids)\n",
      FractionAtLeast(results, 0.5), static_cast<int>(results.size()));
  return out + row;
}

std::string FormatRobustnessCsv(const std::vector<BandResult>& results,
                                double policy_dt) {
  std::string out =
      "band,in_distribution,shape,sr,rs,rs_per_s,rt,rt_std,rt_count,agents\n";
  char row[400];
  for (const BandResult& r : results) {
    const EvalResult& e = r.result;
    std::snprintf(row, sizeof row, "\",%d,%s,%.4f,%.6f,%.5f,%.4f,%.4f,%d,%d\n",
                  r.band.in_distribution ? 1 : 0, e.label.c_str(), e.sr.mean,
                  e.rs.mean, e.rs.mean / policy_dt,
                  e.rt.count > 0 ? e.rt.mean : -1.0, e.rt.std, e.rt.count,
                  static_cast<int>(e.agents.size()));
    out += "\"" + r.band.name + row;  // any length: no buffer truncates it
  }
  return out;
}

}  // namespace t2m::sim
