// Checkpoints: the actor-critic, the optimizer, the normalizers, the
// iteration and the learning rate, in one libtorch archive written
// atomically. Loading checks a header (magic, version, dimensions, layer
// sizes) and refuses a mismatched or unreadable file with a clear error.
#ifndef T2M_RL_CHECKPOINT_H_
#define T2M_RL_CHECKPOINT_H_

#include <torch/optim/adam.h>

#include <string>

#include "rl/actor_critic.h"
#include "rl/policy_metadata.h"
#include "rl/running_stats.h"

namespace t2m::rl {

struct TrainingState {
  long iteration = 0;
  long env_steps = 0;
  double learning_rate = 0;
  // Running episode return (EMA over finished episodes) for metrics.csv; in
  // the checkpoint so that a resumed run's log continues it.
  double episode_return = 0;
  bool have_return = false;
};

struct Normalizers {
  RunningMeanStd obs, state, value;
  // Normalized observations are clipped to ±obs_clip in training
  // (ppo.obs_clip); stored so inference clips the same way. Files written
  // before it was stored load with the default the trainer used then.
  double obs_clip = 10.0;
};

// Reads only the metadata (empty for files written before it existed).
PolicyMetadata ReadPolicyMetadata(const std::string& path);

// True when every weight of `model` is finite.
bool ParametersFinite(ActorCritic& model);

// Throws std::runtime_error (the previous file at `path` stays intact, no
// temporary is left) when the weights are not finite or the write fails,
// e.g. on a full disk. A digest of the weights and normalizers is stored.
void SaveCheckpoint(const std::string& path, ActorCritic& model,
                    torch::optim::Adam* optimizer, const Normalizers& norms,
                    const TrainingState& state,
                    const PolicyMetadata* metadata = nullptr);

// Throws std::runtime_error naming the file and what is wrong ("corrupt"
// when the stored digest does not match or a weight is not finite). `model`
// must have been built with the expected shape; `optimizer` may be null.
TrainingState LoadCheckpoint(const std::string& path, ActorCritic& model,
                             torch::optim::Adam* optimizer, Normalizers& norms);

// The checkpoint's bytes in memory (what SaveCheckpoint writes), and the
// load from them: rank 0 of a distributed run broadcasts its state this way.
// `name` stands for the file in errors.
std::string SerializeCheckpoint(ActorCritic& model,
                                torch::optim::Adam* optimizer,
                                const Normalizers& norms,
                                const TrainingState& state,
                                const PolicyMetadata* metadata = nullptr);
TrainingState LoadCheckpointBytes(const std::string& bytes,
                                  const std::string& name, ActorCritic& model,
                                  torch::optim::Adam* optimizer,
                                  Normalizers& norms);

// Everything a checkpoint or policy file holds, from one read of the file
// (the model is built from the stored shape): what `policy info`, the
// conversions, the export and inference need.
struct CheckpointFile {
  ActorCritic model{nullptr};
  Normalizers norms;
  TrainingState state;
  PolicyMetadata metadata;
  bool has_optimizer = false;  // a training checkpoint, not a policy file
};
// Whether a file with an embedded config must carry the digest over it:
// only `policy reseal` reads one that does not.
enum class Seal { kRequired, kMayBeMissing };
// Throws std::runtime_error as LoadCheckpoint does.
CheckpointFile ReadCheckpointFile(const std::string& path,
                                  Seal seal = Seal::kRequired);

// Reads only the shape stored in a checkpoint (to build the model first).
ActorCriticShape ReadCheckpointShape(const std::string& path);

// True for a training checkpoint (it holds the optimizer state --resume
// needs), false for a policy file.
bool HasOptimizerState(const std::string& path);

}  // namespace t2m::rl

#endif  // T2M_RL_CHECKPOINT_H_
