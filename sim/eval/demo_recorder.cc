#include "sim/eval/demo_recorder.h"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/task/action_space.h"
#include "sim/task/lid_env.h"

namespace t2m::sim {

void ValidateDemoParams(const DemoParams& demo) {
  if (demo.keep_best > demo.episodes)
    throw std::invalid_argument(
        "keeping the best " + std::to_string(demo.keep_best) + " of " +
        std::to_string(demo.episodes) +
        " demo episodes: record at least as many as are kept");
}

DemoSummary RecordDemos(const EnvAssembly& assembly, Controller& controller,
                        const DemoParams& demo) {
  const EnvParams& params = assembly.params();
  ValidateDemoParams(demo);
  const Scene& scene = assembly.scene();
  const std::unique_ptr<LidEnv> owned = assembly.MakeEnv();
  LidEnv& env = *owned;
  const ObservationLayout& layout = env.layout();
  std::vector<double> obs(layout.obs_dim);
  std::vector<float> obs_f(layout.obs_dim), state(layout.state_dim);
  JointValues action{};
  std::ostringstream demos, lid;
  demos.precision(7);
  lid.precision(7);
  demos << "episode,step";
  for (int i = 0; i < layout.obs_dim; ++i) demos << ",obs_" << i;
  for (int i = 0; i < layout.state_dim; ++i) demos << ",state_" << i;
  // Demos are in the policy's action space: on a coupled hand 18 values,
  // J0 = the mean of the controller's J1 and J2 actions (action_space.h).
  const ActionSpace space(params.scene.hand.actuation);
  std::vector<double> policy_action(space.dim());
  for (int i = 0; i < space.dim(); ++i) demos << ",act_" << i;
  demos << ",reward,lid_delta,done\n";
  lid << "episode,time,lid_angle,lid_rotation\n";
  const double dt = params.PolicyDt();
  struct Episode {
    std::string demos, lid;
    int rows = 0;
    double rotation = 0, return_sum = 0;
  };
  std::vector<Episode> recorded(demo.episodes);
  for (int e = 0; e < demo.episodes; ++e) {
    env.Reset(demo.seed + e);
    controller.Reset(ControlContextFor(params));
    Episode& ep = recorded[e];
    std::ostringstream rows, lid_rows;
    rows.precision(7);
    lid_rows.precision(7);
    for (int t = 0; t < demo.steps; ++t) {
      env.ObservationDouble(obs.data());
      env.WriteObservationAndState(obs_f.data(), state.data());
      controller.Observe(SimulatedFeedback(env.scene(), env.data()));
      controller.Act(layout, obs.data(), action.data());
      // The env steps what the 18-d demo says (on a coupled hand the J1/J2
      // split becomes their mean), so cloning it reproduces these states.
      space.Reduce(action.data(), policy_action.data());
      space.Expand(policy_action.data(), action.data());
      const StepResult r = env.Step(action.data());
      ep.rotation += r.lid_delta;
      // done: 1 failure, 2 timeout or the end of the recording.
      const bool last = t + 1 == demo.steps;
      const int done = r.terminated || r.physics_reset ? 1
                       : (r.truncated || last)         ? 2
                                                       : 0;
      rows << e << "," << t;
      for (double v : obs) rows << "," << v;
      for (float v : state) rows << "," << v;
      for (double a : policy_action) rows << "," << a;
      rows << "," << r.reward.total << "," << r.lid_delta << "," << done
           << "\n";
      lid_rows << e << "," << (t + 1) * dt << "," << scene.LidAngle(env.data())
               << "," << ep.rotation << "\n";
      ++ep.rows;
      ep.return_sum += r.reward.total;
      if (done) break;
    }
    ep.demos = rows.str();
    ep.lid = lid_rows.str();
  }
  // The kept episodes, written in recording order (ids stay increasing).
  std::vector<int> order(demo.episodes);
  std::iota(order.begin(), order.end(), 0);
  const int keep = demo.keep_best > 0 ? demo.keep_best : demo.episodes;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return recorded[a].rotation > recorded[b].rotation;
  });
  order.resize(keep);
  std::sort(order.begin(), order.end());
  DemoSummary summary;
  summary.recorded = demo.episodes;
  summary.kept = keep;
  for (const Episode& ep : recorded)
    summary.recorded_mean_rotation += ep.rotation / demo.episodes;
  for (int e : order) {
    demos << recorded[e].demos;
    lid << recorded[e].lid;
    summary.rows += recorded[e].rows;
    summary.mean_return += recorded[e].return_sum / keep;
    summary.mean_rotation += recorded[e].rotation / keep;
  }
  summary.demos_csv = demos.str();
  summary.lid_csv = lid.str();
  return summary;
}

}  // namespace t2m::sim
