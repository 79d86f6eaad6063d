#include "sim/evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/lid_env.h"
#include "sim/thread_pool.h"

namespace t2m::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;

MetricSummary Summarize(const std::vector<double>& values) {
  MetricSummary s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  for (double v : values) s.mean += v;
  s.mean /= values.size();
  for (double v : values) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / values.size());
  return s;
}

std::string Cell(const MetricSummary& m, int digits) {
  if (m.count == 0) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f ± %.*f", digits, m.mean, digits,
                m.std);
  return buffer;
}

}  // namespace

double SuccessTimeLimit(LidShape shape) {
  switch (shape) {
    case LidShape::kCylinder:
      return 2.5;
    case LidShape::kSquare:
      return 5.0;
    case LidShape::kHexagon:
      return 3.5;
  }
  return 2.5;
}

EvalResult Evaluate(const EnvParams& params, const ControllerFactory& factory,
                    const EvalParams& eval,
                    std::shared_ptr<const TactileEncoder> encoder) {
  const Scene scene(params.scene);
  if (!encoder)
    encoder =
        MakeTactileEncoder(params.tactile.encoder, scene.taxels_per_finger());
  const auto pregrasp = LidEnv::PregraspPose(scene, params);
  EvalResult result;
  result.label = LidShapeName(params.scene.lid.shape);
  result.agents.resize(eval.agents);
  const double limit = SuccessTimeLimit(params.scene.lid.shape);
  ThreadPool pool(eval.threads);
  pool.ParallelFor(eval.agents, [&](int begin, int end) {
    LidEnv env(scene, params, encoder, pregrasp);
    std::vector<double> obs(env.layout().obs_dim);
    double action[kNumHandJoints];
    for (int a = begin; a < end; ++a) {
      std::unique_ptr<Controller> controller = factory();
      controller->Reset();
      env.Reset(eval.seed + 7919ull * a);
      AgentResult& r = result.agents[a];
      for (int t = 0; t < eval.steps; ++t) {
        env.ObservationDouble(obs.data());
        controller->Act(env.layout(), obs.data(), action);
        const StepResult s = env.Step(action);
        if (s.physics_reset) break;
        int touching = 0;
        for (bool c : env.tactile().in_contact) touching += c ? 1 : 0;
        r.fingers_in_contact += touching;
        const mjData* d = env.data();
        const int lid_geom = scene.index().lid_geom;
        for (int c = 0; c < d->ncon; ++c)
          if (d->contact[c].geom1 == lid_geom ||
              d->contact[c].geom2 == lid_geom)
            r.deepest_penetration =
                std::max(r.deepest_penetration,
                         -static_cast<double>(d->contact[c].dist));
        r.rotation = env.metrics().lid_rotation;
        r.steps = env.metrics().steps;
        r.first_revolution_time = env.metrics().first_revolution_time;
        if (s.terminated) break;
      }
      r.rs = r.steps > 0 ? r.rotation / r.steps : 0;
      if (r.steps > 0) r.fingers_in_contact /= r.steps;
      r.success =
          r.first_revolution_time >= 0 && r.first_revolution_time <= limit;
    }
  });
  const double dt = params.PolicyDt();
  std::vector<double> rs, rt, sr, contact, depth;
  for (const AgentResult& r : result.agents) {
    contact.push_back(r.fingers_in_contact);
    depth.push_back(r.deepest_penetration);
    rs.push_back(r.rs);
    if (r.rs > 0) rt.push_back(kTwoPi * dt / r.rs);
    sr.push_back(r.success ? 1.0 : 0.0);
  }
  result.rs = Summarize(rs);
  result.rt = Summarize(rt);
  result.sr = Summarize(sr);
  result.fingers_in_contact = Summarize(contact);
  result.deepest_penetration = Summarize(depth);
  return result;
}

std::string FormatPaperTable(
    const std::vector<std::string>& methods,
    const std::vector<std::vector<EvalResult>>& results) {
  std::string out;
  if (results.empty()) return out;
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
        const MetricSummary& s = metric == 0 ? r.rs : metric == 1 ? r.rt : r.sr;
        out += " " + Cell(s, metric == 0 ? 4 : 2) + " |";
        if (s.count > 0) {
          avg.mean += s.mean;
          avg.std += s.std;
          ++shapes;
        }
      }
      if (shapes > 0) avg = {avg.mean / shapes, avg.std / shapes, shapes};
      out += " " + Cell(avg, metric == 0 ? 4 : 2) + " |";
    }
    out += "\n";
  }
  return out;
}

std::string FormatEvalCsv(const std::vector<std::string>& methods,
                          const std::vector<std::vector<EvalResult>>& results) {
  std::string out =
      "method,shape,agents,rs_mean,rs_std,rt_mean,rt_std,rt_count,sr_mean\n";
  char line[256];
  for (size_t m = 0; m < methods.size(); ++m)
    for (const auto& r : results[m]) {
      std::snprintf(
          line, sizeof(line), "%s,%s,%zu,%.6f,%.6f,%.4f,%.4f,%d,%.4f\n",
          methods[m].c_str(), r.label.c_str(), r.agents.size(), r.rs.mean,
          r.rs.std, r.rt.mean, r.rt.std, r.rt.count, r.sr.mean);
      out += line;
    }
  return out;
}

}  // namespace t2m::sim
