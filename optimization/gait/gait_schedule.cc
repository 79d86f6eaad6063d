#include "optimization/gait/gait_schedule.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/config_bindings.h"
#include "common/input_file.h"

namespace t2m::optimization {
namespace {

int FingerFromCode(const std::string& code) {
  for (int f = 0; f < sim::kNumFingers; ++f)
    if (code == sim::FingerCode(static_cast<sim::Finger>(f))) return f;
  throw std::invalid_argument("gait: unknown finger '" + code +
                              "' (expected FF, MF, RF, LF or TH)");
}

GaitPhase Phase(const std::string& name,
                const std::vector<sim::Finger>& holding) {
  GaitPhase phase;
  phase.name = name;
  for (sim::Finger f : holding) phase.contact[static_cast<int>(f)] = true;
  return phase;
}

}  // namespace

GaitSchedule DefaultGait() {
  using F = sim::Finger;
  const std::vector<F> all = {F::kFirst, F::kMiddle, F::kRing, F::kLittle,
                              F::kThumb};
  GaitSchedule gait;
  gait.name = "pairs-then-thumb";
  gait.phases = {
      Phase("hold all", all),
      Phase("FF+MF reposition", {F::kRing, F::kLittle, F::kThumb}),
      Phase("hold all", all),
      Phase("RF+LF reposition", {F::kFirst, F::kMiddle, F::kThumb}),
      Phase("hold all", all),
      Phase("TH reposition", {F::kFirst, F::kMiddle, F::kRing, F::kLittle}),
  };
  return gait;
}

void ValidateGait(const GaitSchedule& gait) {
  if (gait.phases.empty()) throw std::invalid_argument("gait: no phases");
  if (gait.min_holding < 1 || gait.min_holding > sim::kNumFingers)
    throw std::invalid_argument("gait: min_holding must be in [1, 5]");
  std::array<bool, sim::kNumFingers> holds{}, swings{};
  for (size_t p = 0; p < gait.phases.size(); ++p) {
    const GaitPhase& phase = gait.phases[p];
    const std::string where =
        "gait: phase " + std::to_string(p) + " ('" + phase.name + "')";
    if (!(phase.duration > 0) || !std::isfinite(phase.duration))
      throw std::invalid_argument(where + ": duration must be > 0");
    int holding = 0;
    for (int f = 0; f < sim::kNumFingers; ++f) {
      holding += phase.contact[f];
      (phase.contact[f] ? holds : swings)[f] = true;
    }
    if (holding < gait.min_holding)
      throw std::invalid_argument(where + ": " + std::to_string(holding) +
                                  " fingers hold the lid, need at least " +
                                  std::to_string(gait.min_holding));
  }
  for (int f = 0; f < sim::kNumFingers; ++f) {
    const std::string code = sim::FingerCode(static_cast<sim::Finger>(f));
    if (!holds[f])
      throw std::invalid_argument("gait: " + code + " never touches the lid");
    if (!swings[f])
      throw std::invalid_argument(
          "gait: " + code +
          " never lets go; a periodic gait needs a reposition phase for "
          "every finger");
  }
}

namespace {

common::ConfigBindings<GaitSchedule> MakeBindings() {
  common::ConfigBindings<GaitSchedule> b;
  b.Member("name", &GaitSchedule::name);
  b.Member("min_holding", &GaitSchedule::min_holding);
  b.Bind("phases", [](GaitSchedule& gait, const YAML::Node& phases) {
    if (!phases.IsSequence())
      throw std::invalid_argument("'phases' must be a list");
    for (const auto& node : phases) {
      if (!node.IsMap())
        throw std::invalid_argument("every phase must be a map");
      GaitPhase phase;
      phase.name = node["name"] ? node["name"].as<std::string>() : "";
      phase.duration = node["duration"] ? node["duration"].as<double>() : 1.0;
      if (!node["contact"] || !node["contact"].IsSequence())
        throw std::invalid_argument("phase '" + phase.name +
                                    "' needs a 'contact' list");
      for (const auto& code : node["contact"])
        phase.contact[FingerFromCode(code.as<std::string>())] = true;
      gait.phases.push_back(phase);
    }
  });
  return b;
}

}  // namespace

GaitSchedule ParseGaitSchedule(const std::string& yaml_text) {
  static const auto bindings = MakeBindings();
  const std::string source = "gait";
  const YAML::Node root = common::LoadYaml(yaml_text, source);
  if (!root.IsMap() || !root["phases"])
    throw std::invalid_argument("gait: expected a map with a 'phases' list");
  GaitSchedule gait;
  gait.name = "custom";
  try {
    bindings.ApplyMap(gait, root, "", source);
  } catch (const YAML::Exception& e) {  // anything yaml-cpp still refuses
    throw std::invalid_argument("gait: malformed YAML: " + e.msg);
  }
  ValidateGait(gait);
  return gait;
}

GaitSchedule LoadGaitSchedule(const std::string& path) {
  return ParseGaitSchedule(common::ReadInputFile(path, "gait schedule"));
}

KnotSchedule ResolveKnots(const GaitSchedule& gait, int knots) {
  ValidateGait(gait);
  const int phases = static_cast<int>(gait.phases.size());
  if (knots < 2 * phases)
    throw std::invalid_argument(
        "gait: " + std::to_string(knots) + " knots are too few for " +
        std::to_string(phases) + " phases (need 2 per phase)");
  double total = 0;
  for (const auto& p : gait.phases) total += p.duration;
  KnotSchedule s;
  s.knots = knots;
  // Phase p covers knots [round(K·c_p), round(K·c_{p+1})), c = cumulative
  // fraction; at least two knots each so that a swing can lift and land.
  std::vector<int> begin(phases + 1, 0);
  double cumulative = 0;
  for (int p = 0; p < phases; ++p) {
    begin[p] =
        std::max(p == 0 ? 0 : begin[p - 1] + 2,
                 static_cast<int>(std::lround(knots * cumulative / total)));
    cumulative += gait.phases[p].duration;
  }
  begin[phases] = knots;
  if (begin[phases - 1] > knots - 2)
    throw std::invalid_argument("gait: too few knots for the phase durations");
  for (int p = 0; p < phases; ++p)
    for (int k = begin[p]; k < begin[p + 1]; ++k) {
      s.phase.push_back(p);
      s.contact.push_back(gait.phases[p].contact);
    }
  // Hold starts: walk back (cyclically) to the first holding knot of the run.
  s.hold_start.assign(knots, {});
  s.hold_wraps.assign(knots, {});
  for (int k = 0; k < knots; ++k)
    for (int f = 0; f < sim::kNumFingers; ++f) {
      if (!s.contact[k][f]) continue;
      int start = k;
      for (int steps = 0; steps < knots; ++steps) {
        const int prev = (start - 1 + knots) % knots;
        if (!s.contact[prev][f]) break;
        start = prev;
      }
      s.hold_start[k][f] = start;
      s.hold_wraps[k][f] = start > k;
    }
  return s;
}

KnotSchedule RecedingKnots(const KnotSchedule& cycle, int phase) {
  const int knots = cycle.knots;
  if (!cycle.periodic)
    throw std::invalid_argument("gait: a receding horizon needs the cycle");
  if (phase < 0 || phase >= knots)
    throw std::invalid_argument("gait: horizon phase " + std::to_string(phase) +
                                " outside [0, " + std::to_string(knots) + ")");
  KnotSchedule s;
  s.knots = knots;
  s.periodic = false;
  for (int k = 0; k < knots; ++k) {
    s.contact.push_back(cycle.contact[(phase + k) % knots]);
    s.phase.push_back(cycle.phase[(phase + k) % knots]);
  }
  const FingerSet& before = cycle.contact[(phase + knots - 1) % knots];
  s.hold_start.assign(knots, {});
  s.hold_wraps.assign(knots, {});
  for (int f = 0; f < sim::kNumFingers; ++f) {
    int start = 0;
    bool from_before = before[f];  // the run at knot 0 began earlier
    for (int k = 0; k < knots; ++k) {
      if (!s.contact[k][f]) {
        from_before = false;
        continue;
      }
      if (k == 0 || !s.contact[k - 1][f]) start = k;
      s.hold_start[k][f] = start;
      s.hold_wraps[k][f] = from_before && start == 0;
    }
  }
  return s;
}

}  // namespace t2m::optimization
