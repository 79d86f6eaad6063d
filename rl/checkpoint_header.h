// The header every checkpoint starts with: a magic number, the format
// version and the network's shape (dimensions, layer sizes), one int64
// tensor. It is read before anything is allocated, so parsing bounds every
// size: a damaged or hostile file cannot ask for a giant network.
#ifndef T2M_RL_CHECKPOINT_HEADER_H_
#define T2M_RL_CHECKPOINT_HEADER_H_

#include <torch/types.h>

#include <string>

#include "rl/actor_critic.h"

namespace t2m::rl {

torch::Tensor EncodeShapeHeader(const ActorCriticShape& shape);
// Throws std::runtime_error naming `path` (not a checkpoint, another
// version, an implausible shape).
ActorCriticShape ParseShapeHeader(const torch::Tensor& header,
                                  const std::string& path);
// For errors: "obs <n>, state <n>, action <n>, actor [<sizes>], critic [...]"
std::string DescribeShape(const ActorCriticShape& shape);

}  // namespace t2m::rl

#endif  // T2M_RL_CHECKPOINT_HEADER_H_
