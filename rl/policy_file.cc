#include "rl/policy_file.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/input_file.h"
#include "rl/checkpoint.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/env_config.h"
#include "sim/task/observation_layout.h"

namespace t2m::rl {

std::string ToolkitVersion() { return T2M_TOOLKIT_VERSION; }

PolicyMetadata MakePolicyMetadata(const std::string& config_yaml) {
  const sim::EnvParams env =
      sim::ParseEnvConfig(config_yaml, {}, "the policy's config");
  PolicyMetadata m;
  m.env_config = config_yaml;
  m.toolkit_version = ToolkitVersion();
  const std::string& encoder = env.tactile.encoder;
  if (encoder.size() > 3 &&
      encoder.compare(encoder.size() - 3, 3, ".pt") == 0) {
    std::ifstream in =
        common::OpenInputFile(encoder, "tactile encoder", /*binary=*/true);
    std::stringstream bytes;
    bytes << in.rdbuf();
    if (!in || bytes.str().empty())
      throw std::runtime_error("cannot read tactile encoder '" + encoder +
                               "' to embed it in the policy");
    m.encoder_bytes = bytes.str();
  }
  return m;
}

PolicyFileInfo ReadPolicyFile(const std::string& path) {
  CheckpointFile file = ReadCheckpointFile(path);
  PolicyFileInfo info;
  const ActorCriticShape& s = file.model->shape();
  info.obs_dim = s.obs_dim;
  info.state_dim = s.state_dim;
  info.action_dim = s.action_dim;
  info.actor_hidden = s.actor_hidden;
  info.critic_hidden = s.critic_hidden;
  info.iteration = file.state.iteration;
  info.env_steps = file.state.env_steps;
  info.obs_clip = file.norms.obs_clip;
  info.normalizer_samples = file.norms.obs.count();
  info.metadata = std::move(file.metadata);
  info.has_optimizer = file.has_optimizer;
  return info;
}

void EmbedPolicyConfig(const std::string& in, const std::string& config_yaml,
                       const std::string& out) {
  CheckpointFile p = ReadCheckpointFile(in);
  const PolicyMetadata metadata = MakePolicyMetadata(config_yaml);
  // The config must describe this policy's observation.
  const sim::EnvParams env = sim::ParseEnvConfig(config_yaml, {}, "--config");
  const int k = env.scene.taxels_per_finger;
  const int obs_dim =
      sim::ObservationLayout::Make(
          sim::MakeTactileEncoder(env.tactile.encoder, k)->dim(), k,
          env.scene.lid.num_guides)
          .obs_dim;
  if (obs_dim != p.model->shape().obs_dim)
    throw std::runtime_error("policy '" + in + "' expects observations of " +
                             std::to_string(p.model->shape().obs_dim) +
                             " values, the config gives " +
                             std::to_string(obs_dim) +
                             ": it is not the config it was trained with");
  SaveCheckpoint(out, p.model, nullptr, p.norms, p.state, &metadata);
}

void ResealPolicyFile(const std::string& in, const std::string& out) {
  // Sealed already: the normal read succeeds and there is nothing to do.
  bool sealed = true;
  try {
    ReadCheckpointFile(in);
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find("no digest over it") == std::string::npos)
      throw;
    sealed = false;
  }
  if (sealed)
    throw std::runtime_error("'" + in +
                             "' is sealed already (or has no embedded "
                             "config: `policy convert` embeds one)");
  CheckpointFile p = ReadCheckpointFile(in, Seal::kMayBeMissing);
  if (p.has_optimizer)
    throw std::runtime_error(
        "'" + in +
        "' is a training checkpoint: resealing would drop its optimizer "
        "state; reseal the run's policy.pt");
  SaveCheckpoint(out, p.model, nullptr, p.norms, p.state, &p.metadata);
}

}  // namespace t2m::rl
