#include "rl/tactile_dataset.h"

#include <torch/torch.h>

#include <memory>
#include <random>
#include <vector>

#include "rl/tactile_autoencoder.h"
#include "sim/control/scripted_twist.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/env_assembly.h"

namespace t2m::rl {

torch::Tensor CollectTactileDataset(const sim::EnvParams& env,
                                    const TactilePretrainParams& p) {
  // The samples are the actor's raw readings (clamped to ε for
  // tactile.observation: contact), not the encoder's features, so the
  // cheapest built-in encoder serves.
  const sim::EnvAssembly assembly(env, sim::MakeTactileEncoder("pooled", 1));
  const std::unique_ptr<sim::BatchedEnv> batch_owner =
      assembly.MakeBatch(p.envs, p.threads, p.seed);
  sim::BatchedEnv& batch = *batch_owner;
  const sim::Scene& scene = assembly.scene();
  const int k = scene.taxels_per_finger();
  const int features = 2 * sim::kNumFingers * k;
  const sim::ObservationLayout& l = batch.layout();
  std::vector<std::unique_ptr<sim::ScriptedTwistController>> scripted;
  const sim::ControlContext context = sim::ControlContextFor(env);
  for (int i = 0; i < p.envs; ++i) {
    scripted.push_back(std::make_unique<sim::ScriptedTwistController>(
        scene, batch.env(0).pregrasp()));
    scripted.back()->Reset(context);
  }
  std::mt19937 rng(static_cast<unsigned>(p.seed));
  std::uniform_real_distribution<float> uniform(-1, 1);
  torch::Tensor data = torch::empty({int64_t(p.envs) * p.steps, features});
  float* out = data.data_ptr<float>();
  // Controllers and random actions give joint actions; the batch takes the
  // policy's (18 on a coupled hand).
  const sim::ActionSpace& space = batch.action_space();
  std::vector<float> actions(p.envs * space.dim());
  std::vector<double> obs(l.obs_dim), act(sim::kNumHandJoints);
  for (int t = 0; t < p.steps; ++t) {
    for (int i = 0; i < p.envs; ++i) {
      if (i % 2 == 0) {
        for (int j = 0; j < l.obs_dim; ++j)
          obs[j] = batch.buffers().obs[i * l.obs_dim + j];
        scripted[i]->Act(l, obs.data(), act.data());
      } else {
        for (double& v : act) v = uniform(rng);
      }
      space.Reduce(act.data(), &actions[i * space.dim()]);
    }
    batch.Step(actions.data());
    for (int i = 0; i < p.envs; ++i) {
      if (batch.buffers().terminated[i] || batch.buffers().truncated[i])
        scripted[i]->Reset(context);
      TactileFeatures(batch.env(i).actor_tactile(),
                      out + (int64_t(t) * p.envs + i) * features);
    }
  }
  return data;
}

}  // namespace t2m::rl
