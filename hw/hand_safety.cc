#include "hw/hand_safety.h"

#include <algorithm>
#include <cmath>

namespace t2m::hw {

const char* HandModeName(HandMode mode) {
  switch (mode) {
    case HandMode::kIdle:
      return "idle";
    case HandMode::kRunning:
      return "running";
    case HandMode::kHolding:
      return "holding";
    case HandMode::kEStopped:
      return "e-stopped";
  }
  return "?";
}

HandSafety::HandSafety(const SafetyParams& params) : params_(params) {}

void HandSafety::Reset(const sim::JointValues& measured) {
  mode_ = HandMode::kIdle;
  counters_ = {};
  last_seq_ = last_applied_seq_ = 0;
  last_accept_ns_ = 0;
  desired_ = applied_ = measured;
}

void HandSafety::Hold() {
  // Keep the targets the joints are tracking now: no force step, the grasp
  // (and its squeeze) stays as it is.
  desired_ = applied_;
  // A new commander (e.g. a restarted deploy) starts a new sequence.
  last_seq_ = 0;
}

bool HandSafety::HandleCommand(const CommandInput& c, uint64_t now_ns,
                               const sim::JointValues& measured,
                               std::string* why) {
  auto reject = [&](uint64_t& counter, const std::string& reason) {
    ++counter;
    if (why) *why = reason;
    return false;
  };
  if (mode_ == HandMode::kEStopped)
    return reject(counters_.rejected_estopped, "e-stopped: reset first");
  if (!c.known_mode)
    return reject(counters_.rejected_malformed,
                  "unknown command mode " + std::to_string(c.mode_value));
  for (double v : c.positions)
    if (!std::isfinite(v))
      return reject(counters_.rejected_non_finite, "non-finite target");
  sim::JointValues targets{};
  std::string error;
  if (!c.hold &&
      !NamedToPolicyOrder(c.names, c.positions, false, &targets, &error))
    return reject(counters_.rejected_malformed, error);
  const double age =
      (static_cast<double>(now_ns) - static_cast<double>(c.stamp_ns)) * 1e-9;
  if (std::abs(age) > params_.stale_after)
    return reject(counters_.rejected_stale,
                  "stamp " + std::to_string(age) + " s from now");
  if (c.seq <= last_seq_)
    return reject(
        counters_.rejected_out_of_order,
        "seq " + std::to_string(c.seq) + " after " + std::to_string(last_seq_));
  if (!c.hold)
    for (int j = 0; j < sim::kNumHandJoints; ++j) {
      const auto& spec = sim::kHandJoints[j];
      if (targets[j] < spec.lower - params_.limit_margin ||
          targets[j] > spec.upper + params_.limit_margin)
        return reject(counters_.rejected_out_of_range,
                      std::string(spec.name) + " target " +
                          std::to_string(targets[j]) + " rad is outside [" +
                          std::to_string(spec.lower) + ", " +
                          std::to_string(spec.upper) + "] by more than " +
                          std::to_string(params_.limit_margin));
    }
  last_seq_ = last_applied_seq_ = c.seq;
  last_accept_ns_ = now_ns;
  ++counters_.accepted;
  mode_ = HandMode::kRunning;
  if (c.hold) {
    desired_ = measured;
    return true;
  }
  bool clamped = false;
  for (int j = 0; j < sim::kNumHandJoints; ++j) {
    const auto& spec = sim::kHandJoints[j];
    const double v = std::clamp(targets[j], spec.lower, spec.upper);
    clamped |= v != targets[j];
    desired_[j] = v;
  }
  counters_.clamped += clamped;
  return true;
}

void HandSafety::HandleEStop(bool engaged) {
  if (engaged) {
    if (mode_ != HandMode::kEStopped) Hold();
    mode_ = HandMode::kEStopped;
  } else if (mode_ == HandMode::kEStopped) {
    Hold();
    mode_ = HandMode::kIdle;
  }
}

void HandSafety::Fault(const sim::JointValues& at) {
  applied_ = at;
  Hold();
  mode_ = HandMode::kEStopped;
}

const sim::JointValues& HandSafety::Tick(uint64_t now_ns) {
  if (mode_ == HandMode::kRunning &&
      (now_ns - last_accept_ns_) * 1e-9 > params_.watchdog_timeout) {
    ++counters_.watchdog_trips;
    mode_ = HandMode::kHolding;
    Hold();
  }
  if (mode_ != HandMode::kRunning) return applied_;  // frozen
  bool limited = false;
  for (int j = 0; j < sim::kNumHandJoints; ++j) {
    const double step = desired_[j] - applied_[j];
    const double bounded =
        std::clamp(step, -params_.max_step, params_.max_step);
    limited |= bounded != step;
    applied_[j] += bounded;
  }
  counters_.rate_limited += limited;
  return applied_;
}

}  // namespace t2m::hw
