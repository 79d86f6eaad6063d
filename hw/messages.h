// Conversions between the generated DDS types and the toolkit's own, and
// the topic names. Header-only helpers used by both nodes.
#ifndef T2M_HW_MESSAGES_H_
#define T2M_HW_MESSAGES_H_

#include <chrono>
#include <string>
#include <vector>

#include "hw/hand_safety.h"
#include "hw/msg/hand_msgsPubSubTypes.h"

namespace t2m::hw {

inline constexpr const char* kJointStateTopic = "joint_state";
inline constexpr const char* kJointCommandTopic = "joint_command";
inline constexpr const char* kTactileTopic = "tactile_state";
inline constexpr const char* kStatusTopic = "hand_status";
inline constexpr const char* kEStopTopic = "estop";
inline constexpr const char* kLidTopic = "sim/lid_state";

// System clock, ns since the epoch (message stamps; one host or NTP/PTP).
inline uint64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

inline std::vector<std::string> Names(
    const std::vector<eprosima::fastrtps::fixed_string<16>>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) out.emplace_back(n.to_string());
  return out;
}

inline CommandInput ToCommandInput(const msg::JointCommand& m) {
  CommandInput c;
  c.stamp_ns = m.header().stamp_ns();
  c.seq = m.header().seq();
  c.hold = m.mode() == msg::COMMAND_HOLD;
  c.mode_value = static_cast<int>(m.mode());
  c.known_mode =
      m.mode() == msg::COMMAND_POSITION || m.mode() == msg::COMMAND_HOLD;
  c.names = Names(m.name());
  c.positions = m.position();
  return c;
}

inline msg::HandMode ToMessage(HandMode mode) {
  switch (mode) {
    case HandMode::kIdle:
      return msg::HAND_IDLE;
    case HandMode::kRunning:
      return msg::HAND_RUNNING;
    case HandMode::kHolding:
      return msg::HAND_HOLDING;
    case HandMode::kEStopped:
      return msg::HAND_ESTOPPED;
  }
  return msg::HAND_IDLE;
}

inline HandMode FromMessage(msg::HandMode mode) {
  switch (mode) {
    case msg::HAND_RUNNING:
      return HandMode::kRunning;
    case msg::HAND_HOLDING:
      return HandMode::kHolding;
    case msg::HAND_ESTOPPED:
      return HandMode::kEStopped;
    default:
      return HandMode::kIdle;
  }
}

}  // namespace t2m::hw

#endif  // T2M_HW_MESSAGES_H_
