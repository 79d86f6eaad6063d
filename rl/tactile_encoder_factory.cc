#include "rl/tactile_encoder_factory.h"

#include <stdexcept>

#include "rl/checkpoint.h"
#include "rl/learned_tactile_encoder.h"
#include "rl/policy_file.h"
#include "rl/tactile_autoencoder.h"

namespace t2m::rl {
namespace {

bool EndsWith(const std::string& s, const std::string& end) {
  return s.size() > end.size() &&
         s.compare(s.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

std::shared_ptr<const sim::TactileEncoder> MakeTactileEncoder(
    const std::string& name, int taxels_per_finger) {
  if (EndsWith(name, kEmbeddedEncoderSuffix)) {
    const std::string policy = name.substr(
        0, name.size() - std::string(kEmbeddedEncoderSuffix).size());
    const std::string bytes = ReadPolicyMetadata(policy).encoder_bytes;
    if (bytes.empty())
      throw std::runtime_error("policy '" + policy +
                               "' embeds no tactile encoder");
    TactileAutoencoder model =
        LoadTactileAutoencoderFromBytes(bytes, name, taxels_per_finger);
    return std::make_shared<LearnedTactileEncoder>(model);
  }
  if (!EndsWith(name, ".pt"))
    return sim::MakeBuiltinTactileEncoder(name, taxels_per_finger);
  TactileAutoencoder model = LoadTactileAutoencoder(name, taxels_per_finger);
  return std::make_shared<LearnedTactileEncoder>(model);
}

}  // namespace t2m::rl
