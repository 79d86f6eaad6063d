// One free-memory check for every request sized by the user (envs, lid
// variants, agents, network layers): a request the machine cannot hold is
// refused in one line before anything is allocated, instead of swapping
// for minutes or being killed by the kernel.
#ifndef T2M_COMMON_MEMORY_CHECK_H_
#define T2M_COMMON_MEMORY_CHECK_H_

#include <string>

namespace t2m::common {

// MemAvailable from /proc/meminfo in bytes; 0 when unknown (no bound).
double AvailableMemoryBytes();

// Throws std::invalid_argument "<what> needs about N GB, more than this
// machine has free (M GB)" when `bytes` exceeds 80% of the free memory.
void RequireMemory(double bytes, const std::string& what);

// About 1 MB of MuJoCo data and buffers per env, with headroom (measured:
// 1024 envs 1.05 GB resident, 256 slots x 12 lid variants 2.56 GB).
constexpr double kBytesPerEnv = 1.0e6;

}  // namespace t2m::common

#endif  // T2M_COMMON_MEMORY_CHECK_H_
