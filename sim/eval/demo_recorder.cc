#include "sim/eval/demo_recorder.h"

#include <sstream>
#include <vector>

#include "sim/task/lid_env.h"

namespace t2m::sim {

DemoSummary RecordDemos(const EnvParams& params, Controller& controller,
                        const DemoParams& demo,
                        std::shared_ptr<const TactileEncoder> encoder) {
  const Scene scene(params.scene);
  LidEnv env(scene, params, std::move(encoder));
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
  for (int i = 0; i < kNumHandJoints; ++i) demos << ",act_" << i;
  demos << ",reward,lid_delta,done\n";
  lid << "episode,time,lid_angle,lid_rotation\n";
  const double dt = params.PolicyDt();
  DemoSummary summary;
  for (int e = 0; e < demo.episodes; ++e) {
    env.Reset(demo.seed + e);
    controller.Reset(ControlContextFor(params));
    double rotation = 0;
    for (int t = 0; t < demo.steps; ++t) {
      env.ObservationDouble(obs.data());
      env.WriteObservationAndState(obs_f.data(), state.data());
      controller.Observe(SimulatedFeedback(env.scene(), env.data()));
      controller.Act(layout, obs.data(), action.data());
      const StepResult r = env.Step(action.data());
      rotation += r.lid_delta;
      // done: 1 failure, 2 timeout or the end of the recording.
      const bool last = t + 1 == demo.steps;
      const int done = r.terminated || r.physics_reset ? 1
                       : (r.truncated || last)         ? 2
                                                       : 0;
      demos << e << "," << t;
      for (double v : obs) demos << "," << v;
      for (float v : state) demos << "," << v;
      for (double a : action) demos << "," << a;
      demos << "," << r.reward.total << "," << r.lid_delta << "," << done
            << "\n";
      lid << e << "," << (t + 1) * dt << "," << scene.LidAngle(env.data())
          << "," << rotation << "\n";
      ++summary.rows;
      summary.mean_return += r.reward.total / demo.episodes;
      if (done) break;
    }
    summary.mean_rotation += rotation / demo.episodes;
  }
  summary.demos_csv = demos.str();
  summary.lid_csv = lid.str();
  return summary;
}

}  // namespace t2m::sim
