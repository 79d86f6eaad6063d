// A policy file that knows what it is: besides the weights and normalizers,
// policy.pt carries the run's effective config (observation layout, control,
// tactile encoder, reward, lid), the tactile encoder file itself, and the
// toolkit version. Declared without libtorch for the apps (`policy info`,
// and the env a --policy runs in, apps/controller_choice.cc).
#ifndef T2M_RL_POLICY_FILE_H_
#define T2M_RL_POLICY_FILE_H_

#include <cstddef>
#include <string>
#include <vector>

#include "rl/policy_metadata.h"

namespace t2m::rl {

// "0.1.0+g<commit>" (the commit checked out when the build was configured).
std::string ToolkitVersion();

// The metadata of a run trained with `config_yaml`: its encoder's bytes are
// read when tactile.encoder names a file. Throws naming an unreadable one.
PolicyMetadata MakePolicyMetadata(const std::string& config_yaml);

struct PolicyFileInfo {
  int obs_dim = 0, state_dim = 0, action_dim = 0;
  std::vector<int> actor_hidden, critic_hidden;
  long iteration = 0, env_steps = 0;
  double obs_clip = 0, normalizer_samples = 0;
  PolicyMetadata metadata;
  bool has_optimizer = false;  // a training checkpoint (--resume needs it)
  bool self_describing() const { return !metadata.empty(); }
};

// Throws std::runtime_error naming the file when it is not a readable
// tac2motion policy or checkpoint.
PolicyFileInfo ReadPolicyFile(const std::string& path);

// Writes `out` (atomically; may be `in`): the policy of `in` (weights,
// normalizers, progress; no optimizer) with the metadata of `config_yaml`,
// after checking that the config's observation size is the policy's.
void EmbedPolicyConfig(const std::string& in, const std::string& config_yaml,
                       const std::string& out);

// Writes `out` (atomically; may be `in`): the policy `in` with a digest over
// its embedded config, interface and progress, for a file written before
// policy files were sealed (they are refused until resealed). The weights'
// own digest is still checked. Throws for a checkpoint (the optimizer state
// would be lost), a file with no embedded config, or one already sealed.
void ResealPolicyFile(const std::string& in, const std::string& out);

}  // namespace t2m::rl

#endif  // T2M_RL_POLICY_FILE_H_
