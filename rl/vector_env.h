// What the PPO trainer needs from a batch of environments: contiguous
// observation/state/reward/done buffers and auto-reset. BatchedLidEnv adapts
// sim::BatchedEnv; tests implement small tasks directly.
#ifndef T2M_RL_VECTOR_ENV_H_
#define T2M_RL_VECTOR_ENV_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/task/batched_env.h"

namespace t2m::rl {

class VectorEnv {
 public:
  virtual ~VectorEnv() = default;
  virtual int num_envs() const = 0;
  virtual int obs_dim() const = 0;
  virtual int state_dim() const = 0;  // critic input (= obs_dim if none)
  virtual int action_dim() const = 0;
  // Starts fresh episodes in every env, deterministically from `seed`.
  virtual void Reset(uint64_t seed) = 0;
  virtual void Step(const float* actions) = 0;    // [N × action_dim]
  virtual const float* obs() const = 0;           // [N × obs_dim]
  virtual const float* state() const = 0;         // [N × state_dim]
  virtual const float* final_state() const = 0;   // rows valid where done
  virtual const float* reward() const = 0;        // [N]
  virtual const uint8_t* terminated() const = 0;  // [N]
  virtual const uint8_t* truncated() const = 0;   // [N]
  // Optional task metrics averaged over the batch for logs (name, value).
  virtual void StepMetrics(
      std::vector<std::pair<std::string, double>>& out) const {
    (void)out;
  }
};

class BatchedLidEnv : public VectorEnv {
 public:
  explicit BatchedLidEnv(std::unique_ptr<sim::BatchedEnv> batch)
      : batch_(std::move(batch)) {}
  int num_envs() const override { return batch_->size(); }
  int obs_dim() const override { return batch_->layout().obs_dim; }
  int state_dim() const override { return batch_->layout().state_dim; }
  int action_dim() const override { return batch_->action_dim(); }
  void Reset(uint64_t seed) override { batch_->Reset(seed); }
  void Step(const float* actions) override { batch_->Step(actions); }
  const float* obs() const override { return batch_->buffers().obs.data(); }
  const float* state() const override { return batch_->buffers().state.data(); }
  const float* final_state() const override {
    return batch_->buffers().final_state.data();
  }
  const float* reward() const override {
    return batch_->buffers().reward.data();
  }
  const uint8_t* terminated() const override {
    return batch_->buffers().terminated.data();
  }
  const uint8_t* truncated() const override {
    return batch_->buffers().truncated.data();
  }
  void StepMetrics(
      std::vector<std::pair<std::string, double>>& out) const override;
  const sim::BatchedEnv& batch() const { return *batch_; }

 private:
  std::unique_ptr<sim::BatchedEnv> batch_;
};

}  // namespace t2m::rl

#endif  // T2M_RL_VECTOR_ENV_H_
