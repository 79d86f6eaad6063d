#include "sim/task/batched_env.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>

#include "common/seed_mix.h"

namespace t2m::sim {

BatchedEnv::BatchedEnv(std::shared_ptr<const Scene> scene,
                       const EnvParams& params, int num_envs, int num_threads,
                       uint64_t seed,
                       const std::shared_ptr<const TactileEncoder>& encoder)
    : variants_(LidVariants(params)),
      action_space_(params.scene.hand.actuation),
      seed_(seed),
      pool_(num_threads) {
  if (num_envs < 1)
    throw std::invalid_argument("num_envs = " + std::to_string(num_envs) +
                                " must be >= 1");
  if (!encoder)
    throw std::invalid_argument("BatchedEnv needs a tactile encoder");
  const int num_variants = static_cast<int>(variants_.size());
  std::vector<EnvParams> variant_params;
  for (const LidVariant& v : variants_) {
    variant_params.push_back(WithLid(params, v));
    variant_params.back().Validate();
  }
  // The given scene is the lid when it does not vary.
  if (!params.randomization.LidVaries())
    scenes_.push_back(std::move(scene));
  else
    for (const EnvParams& p : variant_params)
      scenes_.push_back(std::make_shared<const Scene>(p.scene));
  slots_.resize(num_envs);
  for (int v = 0; v < num_variants; ++v) {
    const auto pregrasp = LidEnv::PregraspPose(*scenes_[v], variant_params[v]);
    // One workspace model per chunk of envs (one per thread), not per env.
    std::vector<std::shared_ptr<mjModel>> workspaces;
    for (int c = 0; c < pool_.size(); ++c)
      workspaces.push_back(CopyModel(scenes_[v]->model()));
    for (int i = 0; i < num_envs; ++i)
      slots_[i].push_back(std::make_unique<LidEnv>(
          *scenes_[v], variant_params[v], encoder, pregrasp,
          workspaces[pool_.ChunkOf(num_envs, i)]));
    const ObservationLayout& l = slots_[0][v]->layout();
    if (l.obs_dim != slots_[0][0]->layout().obs_dim ||
        l.state_dim != slots_[0][0]->layout().state_dim)
      throw std::invalid_argument(
          "lid " + variants_[v].Name() + " gives another observation size (" +
          std::to_string(l.obs_dim) + "/" + std::to_string(l.state_dim) +
          ") than " + variants_[0].Name());
  }
  active_.assign(num_envs, 0);
  for (int i = 0; i < num_envs; ++i) envs_.push_back(slots_[i][0].get());
  episode_count_.assign(num_envs, 0);
  finished_.assign(num_envs, {});
  physics_reset_.assign(num_envs, 0);
  const ObservationLayout& l = layout();
  buffers_.obs.assign(num_envs * l.obs_dim, 0);
  buffers_.state.assign(num_envs * l.state_dim, 0);
  buffers_.final_obs.assign(num_envs * l.obs_dim, 0);
  buffers_.final_state.assign(num_envs * l.state_dim, 0);
  buffers_.reward.assign(num_envs, 0);
  buffers_.reward_terms.assign(num_envs * kNumRewardTerms, 0);
  buffers_.lid_delta.assign(num_envs, 0);
  buffers_.terminated.assign(num_envs, 0);
  buffers_.truncated.assign(num_envs, 0);
  Reset();
}

uint64_t BatchedEnv::NextEpisodeSeed(int env) {
  // SplitMix-style mixing of (batch seed, env, episode): independent streams.
  return common::MixSeed(
      seed_ + 0x9E3779B97F4A7C15ull * (static_cast<uint64_t>(env) + 1) +
      0xBF58476D1CE4E5B9ull * (episode_count_[env]++));
}

void BatchedEnv::ResetEnv(int i) {
  const uint64_t seed = NextEpisodeSeed(i);
  if (variants_.size() > 1) {
    active_[i] = DrawLidVariant(seed, static_cast<int>(variants_.size()));
    envs_[i] = slots_[i][active_[i]].get();
  }
  envs_[i]->Reset(seed);
}

void BatchedEnv::Reset(uint64_t seed) {
  seed_ = seed;
  std::fill(episode_count_.begin(), episode_count_.end(), 0);
  Reset();
}

void BatchedEnv::Reset() {
  const ObservationLayout& l = layout();
  for (int i = 0; i < size(); ++i) {
    ResetEnv(i);
    envs_[i]->WriteObservationAndState(&buffers_.obs[i * l.obs_dim],
                                       &buffers_.state[i * l.state_dim]);
  }
}

void BatchedEnv::StepRange(const float* actions, int begin, int end) {
  const ObservationLayout& l = layout();
  double action[kNumHandJoints];
  const int a = action_space_.dim();
  for (int i = begin; i < end; ++i) {
    LidEnv& env = *envs_[i];
    action_space_.Expand(&actions[i * a], action);
    const StepResult r = env.Step(action);
    buffers_.reward[i] = static_cast<float>(r.reward.total);
    for (int t = 0; t < kNumRewardTerms; ++t)
      buffers_.reward_terms[i * kNumRewardTerms + t] =
          static_cast<float>(r.reward.weighted[t]);
    buffers_.lid_delta[i] = static_cast<float>(r.lid_delta);
    buffers_.terminated[i] = r.terminated;
    buffers_.truncated[i] = r.truncated;
    physics_reset_[i] = r.physics_reset;
    if (r.terminated || r.truncated) {
      env.WriteObservationAndState(&buffers_.final_obs[i * l.obs_dim],
                                   &buffers_.final_state[i * l.state_dim]);
      finished_[i] = env.metrics();
      if (!r.physics_reset) ResetEnv(i);
    }
    envs_[i]->WriteObservationAndState(&buffers_.obs[i * l.obs_dim],
                                       &buffers_.state[i * l.state_dim]);
  }
}

void BatchedEnv::Step(const float* actions) {
  pool_.ParallelFor(size(), [this, actions](int begin, int end) {
    StepRange(actions, begin, end);
  });
  for (int i = 0; i < size(); ++i) {
    if (buffers_.terminated[i] || buffers_.truncated[i]) ++info_.episodes;
    if (physics_reset_[i]) {
      ++info_.physics_resets;
      spdlog::warn("env {}: physics broken ({}), episode reset ({} so far)", i,
                   envs_[i]->last_physics_failure(), info_.physics_resets);
    }
  }
}

}  // namespace t2m::sim
