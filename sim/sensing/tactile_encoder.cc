#include "sim/sensing/tactile_encoder.h"

#include <algorithm>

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

void PressureTactileEncoder::Encode(const TactileReadings& r,
                                    double* out) const {
  for (int f = 0; f < kNumFingers; ++f) out[f] = r.pressure[f];
}

}  // namespace t2m::sim
