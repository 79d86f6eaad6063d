// A trained PPO policy as a sim::Controller: the deterministic mean action
// of the actor on the normalized observation. Loads a checkpoint written by
// the trainer (policy.pt) and refuses one whose observation size differs.
// Act gives the 22 joint actions for either hand: a coupled policy's 18
// outputs are expanded (sim/task/action_space.h); ActBatch gives the
// policy's own outputs, action_dim() of them.
#ifndef T2M_RL_POLICY_CONTROLLER_H_
#define T2M_RL_POLICY_CONTROLLER_H_

#include <memory>
#include <string>

#include "sim/control/controller.h"

namespace t2m::rl {

class PolicyController : public sim::Controller {
 public:
  // expected_obs_dim: the env's observation size (0 skips the check).
  explicit PolicyController(const std::string& path, int expected_obs_dim = 0);
  ~PolicyController() override;
  void Act(const sim::ObservationLayout& layout, const double* obs,
           double* action) override;
  // The same for `rows` observations at once ([rows × obs_dim] floats in,
  // [rows × action_dim] out): one forward pass (the Python API's batches).
  void ActBatch(const float* obs, int rows, float* actions);
  int obs_dim() const;
  int action_dim() const;
  double obs_clip() const;  // the training clip on normalized observations

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace t2m::rl

#endif  // T2M_RL_POLICY_CONTROLLER_H_
