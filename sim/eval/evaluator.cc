#include "sim/eval/evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/memory_check.h"
#include "common/request_limits.h"
#include "common/thread_pool.h"
#include "sim/task/lid_env.h"

namespace t2m::sim {
using common::ThreadPool;

EvalResult Evaluate(const EnvAssembly& assembly,
                    const ControllerFactory& factory, const EvalParams& eval) {
  const EnvParams& params = assembly.params();
  const Scene& scene = assembly.scene();
  EvalResult result;
  result.label = LidShapeName(params.scene.lid.shape);
  const double limit = SuccessTimeLimit(params.scene.lid.shape);
  const double dt = params.PolicyDt();
  const int steps = eval.StepsFor(params);
  // The CLI's ranges and memory check, for every caller (Python included).
  common::RequireCount(eval.agents, 1, common::kMaxAgents, "agents");
  common::RequireCount(eval.threads, 1, common::kMaxThreads, "threads");
  common::RequireCount(steps, 1, common::kMaxEvalSteps, "steps");
  common::RequireMemory(
      eval.agents * common::EvalAgentBytes(steps) +
          std::min(eval.agents, eval.threads) * common::kBytesPerEnv,
      std::to_string(eval.agents) + " agents x " + std::to_string(steps) +
          " steps");
  result.agents.resize(eval.agents);
  ThreadPool pool(eval.threads);
  pool.ParallelFor(eval.agents, [&](int begin, int end) {
    const std::unique_ptr<LidEnv> owned = assembly.MakeEnv();
    LidEnv& env = *owned;
    std::vector<double> obs(env.layout().obs_dim);
    double action[kNumHandJoints];
    RotationTrace trace;
    for (int a = begin; a < end; ++a) {
      std::unique_ptr<Controller> controller = factory();
      controller->Reset(ControlContextFor(params));
      env.Reset(eval.seed + 7919ull * a);
      AgentResult& r = result.agents[a];
      trace.rotation.clear();
      for (int t = 0; t < steps; ++t) {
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
      static_cast<AgentRotation&>(r) = MeasureAgent(trace, steps, dt, limit);
      r.lid_rotation = trace.rotation;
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
  result.rot_score = summary.rot_score;
  result.task_version = params.task_version;
  result.steps = steps;
  result.policy_dt = dt;
  result.rt = summary.rt;
  result.sr = summary.sr;
  result.fingers_in_contact = Summarize(contact);
  result.deepest_penetration = Summarize(depth);
  return result;
}

}  // namespace t2m::sim
