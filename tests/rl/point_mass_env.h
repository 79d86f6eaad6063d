// A small continuous-control task for the PPO tests: a MuJoCo point mass on
// two slide joints, driven by two force actuators, must reach a target
// drawn per episode. Reward −distance; episodes of 100 steps (timeouts).
#ifndef T2M_TESTS_RL_POINT_MASS_ENV_H_
#define T2M_TESTS_RL_POINT_MASS_ENV_H_

#include <random>
#include <vector>

#include "rl/vector_env.h"
#include "sim/scene/mujoco_handles.h"

namespace t2m::rl {

class PointMassEnv : public VectorEnv {
 public:
  explicit PointMassEnv(int num_envs);
  int num_envs() const override { return static_cast<int>(data_.size()); }
  int obs_dim() const override { return 6; }
  int state_dim() const override { return 6; }
  int action_dim() const override { return 2; }
  void Reset(uint64_t seed) override;
  void Step(const float* actions) override;
  const float* obs() const override { return obs_.data(); }
  const float* state() const override { return obs_.data(); }
  const float* final_state() const override { return final_.data(); }
  const float* reward() const override { return reward_.data(); }
  const uint8_t* terminated() const override { return terminated_.data(); }
  const uint8_t* truncated() const override { return truncated_.data(); }
  double mean_episode_return() const;  // over episodes finished since Reset
  long batch_steps() const { return batch_steps_; }  // Step calls, ever

 private:
  void ResetEnv(int i);
  void Observe(int i, float* out) const;

  sim::ModelPtr model_;
  std::vector<sim::DataPtr> data_;
  std::vector<std::array<double, 2>> target_;
  std::vector<int> steps_;
  std::vector<float> obs_, final_, reward_;
  std::vector<uint8_t> terminated_, truncated_;
  std::vector<double> returns_;
  double finished_sum_ = 0;
  int finished_ = 0;
  long batch_steps_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace t2m::rl

#endif  // T2M_TESTS_RL_POINT_MASS_ENV_H_
