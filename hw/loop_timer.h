// A fixed-rate loop on the steady clock that measures itself: wake-up
// jitter (how late each tick starts) and deadline misses (a cycle whose
// work ends after the next tick was due). Falls behind gracefully: after a
// stall it resynchronizes instead of bursting through missed ticks.
#ifndef T2M_HW_LOOP_TIMER_H_
#define T2M_HW_LOOP_TIMER_H_

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace t2m::hw {

// What a loop reports: how many ticks, how many missed, how late they woke.
struct LoopStats {
  int64_t ticks = 0, deadline_misses = 0;
  double jitter_p50 = 0, jitter_p99 = 0, jitter_max = 0;  // s
  // "600 cycles, 0 deadline misses, wake-up jitter p50 ... ms" (`unit`
  // names the ticks).
  std::string Describe(const char* unit) const;
};

class LoopTimer {
 public:
  explicit LoopTimer(double rate_hz);
  // Sleeps until the next tick is due; returns this wake-up's lateness (s).
  double Wait();
  // Marks the end of the current cycle's work.
  void EndCycle();

  int64_t ticks() const { return ticks_; }
  int64_t deadline_misses() const { return misses_; }
  double period() const { return period_.count(); }
  // Percentile (0-100) of the wake-up lateness, s.
  double JitterPercentile(double p) const;
  double MaxJitter() const;
  LoopStats Stats() const;

 private:
  using Clock = std::chrono::steady_clock;
  std::chrono::duration<double> period_;
  Clock::time_point next_;
  int64_t ticks_ = 0, misses_ = 0;
  std::vector<double> jitter_;
};

// p-th percentile (0-100) of `values` by nearest rank; 0 when empty.
double Percentile(std::vector<double> values, double p);

}  // namespace t2m::hw

#endif  // T2M_HW_LOOP_TIMER_H_
