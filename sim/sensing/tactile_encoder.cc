#include "sim/sensing/tactile_encoder.h"

#include <algorithm>
#include <stdexcept>

namespace t2m::sim {

void IdentityTactileEncoder::Encode(const TactileReadings& r,
                                    double* out) const {
  std::copy(r.penetration.begin(), r.penetration.end(), out);
}

void PooledTactileEncoder::Encode(const TactileReadings& r, double* out) const {
  const int k = r.taxels_per_finger;
  for (int f = 0; f < kNumFingers; ++f) {
    const auto cd = r.penetration.begin() + f * k;
    const auto d = r.distance.begin() + f * k;
    out[3 * f] = r.grasp_quality[f];
    out[3 * f + 1] = *std::max_element(cd, cd + k);
    out[3 * f + 2] = 100.0 * *std::min_element(d, d + k);
  }
}

std::unique_ptr<TactileEncoder> MakeBuiltinTactileEncoder(
    const std::string& name, int taxels_per_finger) {
  if (name == "identity")
    return std::make_unique<IdentityTactileEncoder>(taxels_per_finger);
  if (name == "pooled") return std::make_unique<PooledTactileEncoder>();
  throw std::invalid_argument(
      "tactile.encoder '" + name +
      "' is not built into sim/: expected pooled or identity "
      "(pretrained *.pt encoders are loaded by rl::MakeTactileEncoder)");
}

}  // namespace t2m::sim
