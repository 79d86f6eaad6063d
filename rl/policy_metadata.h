// What a self-describing policy file carries besides its weights (written
// by SaveCheckpoint, read by ReadPolicyMetadata in rl/checkpoint.h and by
// rl/policy_file.h). Plain data, no libtorch.
#ifndef T2M_RL_POLICY_METADATA_H_
#define T2M_RL_POLICY_METADATA_H_

#include <string>

namespace t2m::rl {

// What SaveCheckpoint embeds (empty for files written before it existed).
struct PolicyMetadata {
  std::string env_config;       // the run's config.yaml text
  std::string encoder_bytes;    // the tactile encoder file; "" = built in
  std::string toolkit_version;  // ToolkitVersion() of the writer
  bool empty() const { return env_config.empty(); }
};

// tactile.encoder names the encoder embedded in policy P as P + this.
inline constexpr char kEmbeddedEncoderSuffix[] = "#tactile_encoder";
inline std::string EmbeddedEncoderName(const std::string& policy_path) {
  return policy_path + kEmbeddedEncoderSuffix;
}

}  // namespace t2m::rl

#endif  // T2M_RL_POLICY_METADATA_H_
