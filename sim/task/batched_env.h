// N lid-twisting envs stepped on a thread pool, EnvPool-style: one mjData
// and workspace per env, auto-reset, contiguous row-major batch buffers.
// A done env's final observation/state (before the reset) is kept for the
// trainer's timeout bootstrap. No allocation in Step() after construction.
// When the config varies the lid (lid_variants.h), every env slot holds one
// env per lid variant and each episode activates the one its seed draws.
#ifndef T2M_SIM_TASK_BATCHED_ENV_H_
#define T2M_SIM_TASK_BATCHED_ENV_H_

#include <cstdint>
#include <memory>
#include <vector>

#include "common/thread_pool.h"
#include "sim/task/action_space.h"
#include "sim/task/lid_env.h"
#include "sim/task/lid_variants.h"

namespace t2m::sim {

struct BatchBuffers {
  std::vector<float> obs, state;  // [N × obs_dim], [N × state_dim]
  std::vector<float> final_obs, final_state;  // rows valid where done
  std::vector<float> reward;                  // [N]
  std::vector<float> reward_terms;            // [N × kNumRewardTerms] weighted
  std::vector<float> lid_delta;               // [N] rad
  std::vector<uint8_t> terminated, truncated;  // [N]
};

struct BatchInfo {
  long physics_resets = 0;  // cumulative NaN/instability resets
  long episodes = 0;        // cumulative finished episodes
};

class BatchedEnv {
 public:
  BatchedEnv(std::shared_ptr<const Scene> scene, const EnvParams& params,
             int num_envs, int num_threads, uint64_t seed,
             const std::shared_ptr<const TactileEncoder>& encoder);

  // Resets every env (episode seeds derive from the batch seed).
  void Reset();
  // Re-seeds the batch and resets every env: after Reset(s) the batch
  // behaves exactly as a new BatchedEnv built with seed s.
  void Reset(uint64_t seed);
  // actions: [N × action_dim()] row-major, in the policy's action space
  // (22 independent, 18 coupled: action_space.h).
  void Step(const float* actions);
  int action_dim() const { return action_space_.dim(); }
  const ActionSpace& action_space() const { return action_space_; }

  int size() const { return static_cast<int>(envs_.size()); }
  const ObservationLayout& layout() const { return envs_[0]->layout(); }
  // The lids episodes draw from, and the one env i's episode uses.
  const std::vector<LidVariant>& lid_variants() const { return variants_; }
  int lid_variant(int i) const { return active_[i]; }
  const BatchBuffers& buffers() const { return buffers_; }
  const BatchInfo& info() const { return info_; }
  const LidEnv& env(int i) const { return *envs_[i]; }
  // Metrics of the episode that just ended in env i (valid where done).
  const EpisodeMetrics& finished_metrics(int i) const { return finished_[i]; }

 private:
  uint64_t NextEpisodeSeed(int env);
  // Starts env i's next episode (drawing its lid variant).
  void ResetEnv(int i);
  void StepRange(const float* actions, int begin, int end);

  std::vector<LidVariant> variants_;
  ActionSpace action_space_;
  std::vector<std::shared_ptr<const Scene>> scenes_;         // one per variant
  std::vector<std::vector<std::unique_ptr<LidEnv>>> slots_;  // [env][variant]
  std::vector<LidEnv*> envs_;  // the active env of each slot
  std::vector<int> active_;    // its variant
  std::vector<uint64_t> episode_count_;
  std::vector<EpisodeMetrics> finished_;
  std::vector<uint8_t> physics_reset_;
  BatchBuffers buffers_;
  BatchInfo info_;
  uint64_t seed_;
  common::ThreadPool pool_;
};

}  // namespace t2m::sim

#endif  // T2M_SIM_TASK_BATCHED_ENV_H_
