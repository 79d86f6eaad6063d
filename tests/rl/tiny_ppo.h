// PPO settings small enough for a unit test: 4 envs × 8 steps, 16-unit
// networks, 2 epochs of 16-sample minibatches, 1 worker thread. Each test
// sets what it varies (seed, checkpoint_every, learning rate, overlap).
#ifndef T2M_TESTS_RL_TINY_PPO_H_
#define T2M_TESTS_RL_TINY_PPO_H_

#include "rl/ppo_params.h"

namespace t2m::rl {

inline PpoParams TinyPpoParams() {
  PpoParams p;
  p.actor_hidden = {16};
  p.critic_hidden = {16};
  p.num_envs = 4;
  p.horizon = 8;
  p.minibatch_size = 16;
  p.mini_epochs = 2;
  p.threads = 1;
  return p;
}

}  // namespace t2m::rl

#endif  // T2M_TESTS_RL_TINY_PPO_H_
