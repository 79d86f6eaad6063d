// The sizes a user may ask for, in one place for every front end (the CLI's
// ranges, the Python VectorEnv and evaluate, the trainer): a thread count
// past the machine's sense spawns tens of thousands of threads, an agent or
// env count past the memory check swaps for minutes.
#ifndef T2M_COMMON_REQUEST_LIMITS_H_
#define T2M_COMMON_REQUEST_LIMITS_H_

#include <stdexcept>
#include <string>

namespace t2m::common {

inline constexpr int kMaxThreads = 256;         // worker threads per pool
inline constexpr int kMaxEnvs = 100000;         // envs in one batch
inline constexpr int kMaxAgents = 100000;       // agents in one evaluation
inline constexpr int kMaxEvalSteps = 10000000;  // policy steps per episode

// Throws std::invalid_argument "<what> must be in [lo, hi], got <value>".
inline void RequireCount(long long value, long long lo, long long hi,
                         const std::string& what) {
  if (value < lo || value > hi)
    throw std::invalid_argument(what + " must be in [" + std::to_string(lo) +
                                ", " + std::to_string(hi) + "], got " +
                                std::to_string(value));
}

// About the bytes one evaluated agent keeps: its lid trace (8 B per step)
// and its result.
inline double EvalAgentBytes(int steps) { return 8.0 * steps + 256.0; }

}  // namespace t2m::common

#endif  // T2M_COMMON_REQUEST_LIMITS_H_
