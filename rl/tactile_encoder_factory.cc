#include "rl/tactile_encoder_factory.h"

#include <mutex>
#include <stdexcept>

#include "rl/checkpoint.h"
#include "rl/learned_tactile_encoder.h"
#include "rl/tactile_autoencoder.h"
#include "sim/sensing/tactile_encoder_registry.h"

namespace t2m::rl {
namespace {

std::shared_ptr<const sim::TactileEncoder> MakeEmbedded(const std::string& name,
                                                        int taxels_per_finger) {
  const std::string policy =
      name.substr(0, name.size() - std::string(kEmbeddedEncoderSuffix).size());
  const std::string bytes = ReadPolicyMetadata(policy).encoder_bytes;
  if (bytes.empty())
    throw std::runtime_error("policy '" + policy +
                             "' embeds no tactile encoder");
  TactileAutoencoder model =
      LoadTactileAutoencoderFromBytes(bytes, name, taxels_per_finger);
  return std::make_shared<LearnedTactileEncoder>(model);
}

std::shared_ptr<const sim::TactileEncoder> MakePretrained(
    const std::string& path, int taxels_per_finger) {
  TactileAutoencoder model = LoadTactileAutoencoder(path, taxels_per_finger);
  return std::make_shared<LearnedTactileEncoder>(model);
}

}  // namespace

void ProvideLearnedTactileEncoders() {
  static std::once_flag once;
  std::call_once(once, [] {
    sim::ProvideTactileEncoderMaker("pretrained", MakePretrained);
    sim::ProvideTactileEncoderMaker("embedded", MakeEmbedded);
  });
}

}  // namespace t2m::rl
