#include "sim/eval/rotation_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/math_constants.h"
#include "common/param_check.h"

namespace t2m::sim {
using common::Require;
namespace {
using common::kTwoPi;
}  // namespace

double SuccessTimeLimit(LidShape shape) {
  return SpecOf(shape).success_time_limit;
}

bool RevolvedWithinLimit(double first_revolution_time, double limit) {
  // A small tolerance so that a revolution completed on the step that lands
  // on the limit counts (t·dt accumulates rounding).
  return first_revolution_time >= 0 && first_revolution_time <= limit + 1e-9;
}

AgentRotation MeasureAgent(const RotationTrace& trace, int evaluation_steps,
                           double dt, double success_limit) {
  Require(evaluation_steps >= 1, "evaluation steps", evaluation_steps, ">= 1");
  Require(dt > 0, "dt", dt, "> 0 s");
  Require(success_limit > 0, "success limit", success_limit, "> 0 s");
  const int n = static_cast<int>(trace.rotation.size());
  if (n > evaluation_steps)
    throw std::invalid_argument("rotation trace of " + std::to_string(n) +
                                " steps is longer than the evaluation's " +
                                std::to_string(evaluation_steps));
  AgentRotation a;
  a.steps = n;
  a.rotation = n > 0 ? trace.rotation.back() : 0.0;
  a.rs = a.rotation / evaluation_steps;
  double clamped = 0, previous = 0;
  for (int t = 0; t < n; ++t) {
    clamped += std::clamp(trace.rotation[t] - previous, -kRotScoreClamp,
                          kRotScoreClamp);
    previous = trace.rotation[t];
  }
  a.rot_score = clamped / evaluation_steps;
  for (int t = 0; t < n; ++t)
    if (trace.rotation[t] >= kTwoPi) {
      a.first_revolution_time = (t + 1) * dt;
      break;
    }
  a.success = RevolvedWithinLimit(a.first_revolution_time, success_limit);
  return a;
}

MetricSummary Summarize(const std::vector<double>& values) {
  MetricSummary s;
  s.count = s.of = static_cast<int>(values.size());
  if (values.empty()) return s;
  for (double v : values) s.mean += v;
  s.mean /= values.size();
  for (double v : values) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / values.size());
  return s;
}

RotationSummary SummarizeAgents(const std::vector<AgentRotation>& agents) {
  std::vector<double> rs, rt, sr, rot_score;
  for (const AgentRotation& a : agents) {
    rs.push_back(a.rs);
    rot_score.push_back(a.rot_score);
    if (a.first_revolution_time >= 0) rt.push_back(a.first_revolution_time);
    sr.push_back(a.success ? 1.0 : 0.0);
  }
  RotationSummary s{Summarize(rs), Summarize(rt), Summarize(sr),
                    Summarize(rot_score)};
  s.rt.of = static_cast<int>(agents.size());
  return s;
}

std::string FormatMetric(const MetricSummary& m, int digits, bool with_count) {
  if (m.count == 0) return with_count ? "–" : "n/a";
  char buffer[96];
  if (with_count)
    std::snprintf(buffer, sizeof(buffer), "%.*f ± %.*f (%d/%d)", digits, m.mean,
                  digits, m.std, m.count, m.of);
  else
    std::snprintf(buffer, sizeof(buffer), "%.*f ± %.*f", digits, m.mean, digits,
                  m.std);
  return buffer;
}

}  // namespace t2m::sim
