// Generalized advantage estimation (Schulman et al. 2016) over a rollout of
// T steps × N envs, with timeouts bootstrapped: the trainer passes, for each
// step, the value of the next state — V(s_{t+1}), or V(final state) when the
// episode was truncated at t — and the episode-end flags.
#ifndef T2M_RL_GAE_H_
#define T2M_RL_GAE_H_

#include <cstdint>

namespace t2m::rl {

// δ_t = r_t + γ·(1 − terminated_t)·next_value_t − value_t
// A_t = δ_t + γλ·(1 − done_t)·A_{t+1},  done = terminated or truncated
// returns_t = A_t + value_t. All arrays are [T × N] row-major by time.
void ComputeGae(int steps, int envs, const float* rewards, const float* values,
                const float* next_values, const uint8_t* terminated,
                const uint8_t* done, float gamma, float lambda,
                float* advantages, float* returns);

}  // namespace t2m::rl

#endif  // T2M_RL_GAE_H_
