// libFuzzer: HandSafety over arbitrary command sequences (names, values,
// modes, stamps, e-stops, ticks). Invariants checked on every tick: the
// applied targets stay finite, inside the joint limits, and move at most
// max_step per tick.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "hw/hand_safety.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace t2m;
  FuzzedDataProvider in(data, size);
  hw::SafetyParams params;
  hw::HandSafety safety(params);
  sim::JointValues rest{};
  for (int j = 0; j < sim::kNumHandJoints; ++j)
    rest[j] = 0.5 * (sim::kHandJoints[j].lower + sim::kHandJoints[j].upper);
  safety.Reset(rest);
  uint64_t now = 1'000'000'000ull;
  sim::JointValues previous = safety.applied();
  while (in.remaining_bytes() > 0) {
    switch (in.ConsumeIntegralInRange<int>(0, 3)) {
      case 0: {
        hw::CommandInput c;
        c.seq = in.ConsumeIntegralInRange<uint64_t>(0, 100);
        c.stamp_ns = now - in.ConsumeIntegralInRange<uint64_t>(0, 500'000'000);
        c.hold = in.ConsumeBool();
        c.known_mode = in.ConsumeBool();
        const int n = in.ConsumeIntegralInRange<int>(0, 24);
        for (int i = 0; i < n; ++i) {
          const int j = in.ConsumeIntegralInRange<int>(0, 23);
          c.names.push_back(j < sim::kNumHandJoints
                                ? sim::kHandJoints[j].name
                                : in.ConsumeRandomLengthString(16));
          c.positions.push_back(in.ConsumeFloatingPoint<double>());
        }
        if (in.ConsumeBool() && !c.positions.empty()) c.positions.pop_back();
        safety.HandleCommand(c, now, rest);
        break;
      }
      case 1:
        safety.HandleEStop(in.ConsumeBool());
        break;
      default: {
        now += in.ConsumeIntegralInRange<uint64_t>(0, 100'000'000);
        const sim::JointValues& a = safety.Tick(now);
        for (int j = 0; j < sim::kNumHandJoints; ++j) {
          const auto& spec = sim::kHandJoints[j];
          if (!std::isfinite(a[j]) || a[j] < spec.lower - 1e-12 ||
              a[j] > spec.upper + 1e-12 ||
              std::abs(a[j] - previous[j]) > params.max_step + 1e-12)
            std::abort();  // an invariant of the hand's safety broke
        }
        previous = a;
      }
    }
  }
  return 0;
}
