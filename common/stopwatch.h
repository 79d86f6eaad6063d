// Wall-clock seconds since a start point, for the per-phase timings that
// training and the benchmarks log.
#ifndef T2M_COMMON_STOPWATCH_H_
#define T2M_COMMON_STOPWATCH_H_

#include <chrono>

namespace t2m::common {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                         start_)
        .count();
  }
  // Seconds since the start or the last Lap, and restarts.
  double Lap() {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return seconds;
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace t2m::common

#endif  // T2M_COMMON_STOPWATCH_H_
