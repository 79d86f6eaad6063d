#include "rl/tactile_encoder_factory.h"

#include "rl/learned_tactile_encoder.h"
#include "rl/tactile_autoencoder.h"

namespace t2m::rl {

std::shared_ptr<const sim::TactileEncoder> MakeTactileEncoder(
    const std::string& name, int taxels_per_finger) {
  const bool is_file =
      name.size() > 3 && name.compare(name.size() - 3, 3, ".pt") == 0;
  if (!is_file) return sim::MakeBuiltinTactileEncoder(name, taxels_per_finger);
  TactileAutoencoder model = LoadTactileAutoencoder(name, taxels_per_finger);
  return std::make_shared<LearnedTactileEncoder>(model);
}

}  // namespace t2m::rl
