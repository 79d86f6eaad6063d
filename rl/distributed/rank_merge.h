// What decentralized distributed PPO exchanges (as in DD-PPO and rl_games'
// multi-GPU mode): the gradients of every minibatch step averaged in one
// all-reduce of a flat buffer, and the moments of every rank's new samples
// merged exactly (Chan et al.) so every rank's normalizers stay identical.
#ifndef T2M_RL_DISTRIBUTED_RANK_MERGE_H_
#define T2M_RL_DISTRIBUTED_RANK_MERGE_H_

#include <torch/types.h>

#include <string>
#include <vector>

#include "rl/distributed/process_group.h"
#include "rl/running_stats.h"

namespace t2m::rl::distributed {

// The moments of the union of every rank's samples, for each entry of
// `local` (the same list on every rank; a rank may have count 0). Two
// all-reduces of doubles: the means, then the spread around the global mean.
std::vector<Moments> AllReduceMoments(ProcessGroup& group,
                                      const std::vector<Moments>& local);

// Replaces each parameter's gradient with its mean over the ranks, and each
// of `scalars` with its mean, in one all-reduce of a flat float buffer.
// Parameters without a gradient count as zero.
void AverageGradients(ProcessGroup& group,
                      const std::vector<torch::Tensor>& parameters,
                      std::vector<double>& scalars);

// Every rank gets rank 0's bytes (a serialized checkpoint).
std::string BroadcastBytes(ProcessGroup& group, const std::string& bytes);

}  // namespace t2m::rl::distributed

#endif  // T2M_RL_DISTRIBUTED_RANK_MERGE_H_
