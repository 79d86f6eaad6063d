// The SplitMix64 finalizer: spreads the bits of a 64-bit value so that
// nearby inputs (seed + env, seed + episode) give independent-looking
// outputs. One definition for every seed stream derived in the toolkit.
#ifndef T2M_COMMON_SEED_MIX_H_
#define T2M_COMMON_SEED_MIX_H_

#include <cstdint>

namespace t2m::common {

inline uint64_t MixSeed(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace t2m::common

#endif  // T2M_COMMON_SEED_MIX_H_
