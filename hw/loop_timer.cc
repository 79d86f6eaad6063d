#include "hw/loop_timer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

namespace t2m::hw {

LoopTimer::LoopTimer(double rate_hz)
    : period_(1.0 / rate_hz), next_(Clock::now()) {
  jitter_.reserve(1 << 16);
}

double LoopTimer::Wait() {
  next_ += std::chrono::duration_cast<Clock::duration>(period_);
  std::this_thread::sleep_until(next_);
  const auto now = Clock::now();
  const double late = std::chrono::duration<double>(now - next_).count();
  if (late > period_.count()) next_ = now;  // stalled: resynchronize
  ++ticks_;
  if (jitter_.size() < jitter_.capacity()) jitter_.push_back(late);
  return late;
}

void LoopTimer::EndCycle() {
  const auto due = next_ + std::chrono::duration_cast<Clock::duration>(period_);
  if (Clock::now() > due) ++misses_;
}

double Percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  const size_t rank = std::min(
      values.size() - 1,
      static_cast<size_t>(std::ceil(p / 100.0 * values.size())) - (p > 0));
  std::nth_element(values.begin(), values.begin() + rank, values.end());
  return values[rank];
}

double LoopTimer::JitterPercentile(double p) const {
  return Percentile(jitter_, p);
}

double LoopTimer::MaxJitter() const {
  return jitter_.empty() ? 0
                         : *std::max_element(jitter_.begin(), jitter_.end());
}

LoopStats LoopTimer::Stats() const {
  return {ticks_, misses_, JitterPercentile(50), JitterPercentile(99),
          MaxJitter()};
}

std::string LoopStats::Describe(const char* unit) const {
  char text[200];
  std::snprintf(text, sizeof(text),
                "%lld %s, %lld deadline misses, wake-up jitter p50 %.3f ms "
                "p99 %.3f ms max %.3f ms",
                static_cast<long long>(ticks), unit,
                static_cast<long long>(deadline_misses), 1e3 * jitter_p50,
                1e3 * jitter_p99, 1e3 * jitter_max);
  return text;
}

}  // namespace t2m::hw
