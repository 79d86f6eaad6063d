#include "sim/eval/evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/thread_pool.h"
#include "sim/task/lid_env.h"

namespace t2m::sim {
using common::ThreadPool;

EvalResult Evaluate(const EnvParams& params, const ControllerFactory& factory,
                    const EvalParams& eval,
                    std::shared_ptr<const TactileEncoder> encoder) {
  const Scene scene(params.scene);
  if (!encoder) throw std::invalid_argument("Evaluate needs a tactile encoder");
  const auto pregrasp = LidEnv::PregraspPose(scene, params);
  EvalResult result;
  result.label = LidShapeName(params.scene.lid.shape);
  result.agents.resize(eval.agents);
  const double limit = SuccessTimeLimit(params.scene.lid.shape);
  const double dt = params.PolicyDt();
  ThreadPool pool(eval.threads);
  pool.ParallelFor(eval.agents, [&](int begin, int end) {
    LidEnv env(scene, params, encoder, pregrasp);
    std::vector<double> obs(env.layout().obs_dim);
    double action[kNumHandJoints];
    RotationTrace trace;
    for (int a = begin; a < end; ++a) {
      std::unique_ptr<Controller> controller = factory();
      controller->Reset(ControlContextFor(params));
      env.Reset(eval.seed + 7919ull * a);
      AgentResult& r = result.agents[a];
      trace.rotation.clear();
      for (int t = 0; t < eval.steps; ++t) {
        env.ObservationDouble(obs.data());
        controller->Observe(SimulatedFeedback(scene, env.data()));
        controller->Act(env.layout(), obs.data(), action);
        const StepResult s = env.Step(action);
        if (s.physics_reset) break;  // the episode ended without a result
        trace.rotation.push_back(env.metrics().lid_rotation);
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
        if (s.terminated || s.truncated) break;
      }
      static_cast<AgentRotation&>(r) =
          MeasureAgent(trace, eval.steps, dt, limit);
      if (r.steps > 0) r.fingers_in_contact /= r.steps;
    }
  });
  std::vector<double> contact, depth;
  for (const AgentResult& r : result.agents) {
    contact.push_back(r.fingers_in_contact);
    depth.push_back(r.deepest_penetration);
  }
  const RotationSummary summary = SummarizeAgents(
      std::vector<AgentRotation>(result.agents.begin(), result.agents.end()));
  result.rs = summary.rs;
  result.rt = summary.rt;
  result.sr = summary.sr;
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
        out += " " + FormatMetric(s, metric == 0 ? 4 : 2, metric == 1) + " |";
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
      "method,shape,agents,rs_mean,rs_std,rt_mean,rt_std,rt_count,sr_mean\n";
  // rt_* are over the rt_count agents that completed a revolution (empty
  // when none did).
  char line[256];
  for (size_t m = 0; m < methods.size(); ++m)
    for (const auto& r : results[m]) {
      char rt[64] = ",";
      if (r.rt.count > 0)
        std::snprintf(rt, sizeof(rt), "%.4f,%.4f", r.rt.mean, r.rt.std);
      std::snprintf(line, sizeof(line), "%s,%s,%zu,%.6f,%.6f,%s,%d,%.4f\n",
                    methods[m].c_str(), r.label.c_str(), r.agents.size(),
                    r.rs.mean, r.rs.std, rt, r.rt.count, r.sr.mean);
      out += line;
    }
  return out;
}

}  // namespace t2m::sim
