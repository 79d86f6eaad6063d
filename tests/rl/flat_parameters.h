// Every weight of a model in one vector, to compare runs bit for bit.
#ifndef T2M_TESTS_RL_FLAT_PARAMETERS_H_
#define T2M_TESTS_RL_FLAT_PARAMETERS_H_

#include <vector>

#include "rl/actor_critic.h"

namespace t2m::rl {

inline std::vector<float> FlatParameters(ActorCritic& model) {
  std::vector<float> out;
  for (const auto& p : model->parameters()) {
    const auto c = p.detach().contiguous();
    out.insert(out.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  }
  return out;
}

}  // namespace t2m::rl

#endif  // T2M_TESTS_RL_FLAT_PARAMETERS_H_
