#include "rl/gae.h"

namespace t2m::rl {

void ComputeGae(int steps, int envs, const float* rewards, const float* values,
                const float* next_values, const uint8_t* terminated,
                const uint8_t* done, float gamma, float lambda,
                float* advantages, float* returns) {
  for (int e = 0; e < envs; ++e) {
    float next_advantage = 0;
    for (int t = steps - 1; t >= 0; --t) {
      const int i = t * envs + e;
      const float alive = terminated[i] ? 0.0f : 1.0f;
      const float carry = done[i] ? 0.0f : 1.0f;
      const float delta =
          rewards[i] + gamma * alive * next_values[i] - values[i];
      next_advantage = delta + gamma * lambda * carry * next_advantage;
      advantages[i] = next_advantage;
      returns[i] = next_advantage + values[i];
    }
  }
}

}  // namespace t2m::rl
