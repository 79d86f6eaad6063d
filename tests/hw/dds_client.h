// The tests' own DDS participant on the bridge: reads what a hand (hwsim,
// ros-adapter) publishes, can command and e-stop it.
#ifndef T2M_TESTS_HW_DDS_CLIENT_H_
#define T2M_TESTS_HW_DDS_CLIENT_H_

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "hw/dds_participant.h"
#include "hw/messages.h"

namespace t2m::hw {

using Clock = std::chrono::steady_clock;

// The test's own participant: reads what the hand publishes, can command it.
class Client {
 public:
  explicit Client(const DdsParams& params)
      : participant_(params, "t2m_test_client"),
        states_(participant_, kJointStateTopic, TopicKind::kStream, 60),
        statuses_(participant_, kStatusTopic, TopicKind::kLatched, 10),
        lids_(participant_, kLidTopic, TopicKind::kStream, 60),
        tactiles_(participant_, kTactileTopic, TopicKind::kStream, 60),
        commands_(participant_, kJointCommandTopic, TopicKind::kCommand, 10),
        estops_(participant_, kEStopTopic, TopicKind::kLatched, 10) {}
  explicit Client(int domain) : Client(Params(domain)) {}
  static DdsParams Params(int domain) {
    DdsParams p;
    p.domain_id = domain;
    return p;
  }

  // Waits for a fresh joint state; false on timeout.
  bool State(msg::JointState* out, double timeout = 5) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout);
    while (Clock::now() < end)
      if (states_.WaitForData(0.1) && states_.TakeLatest(out)) return true;
    return false;
  }
  bool Tactile(msg::TactileState* out, double timeout = 5) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout);
    while (Clock::now() < end)
      if (tactiles_.WaitForData(0.1) && tactiles_.TakeLatest(out)) return true;
    return false;
  }
  bool Status(msg::HandStatus* out, double timeout = 2) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout);
    while (Clock::now() < end)
      if (statuses_.WaitForData(0.1) && statuses_.TakeLatest(out)) return true;
    return false;
  }
  // Waits until the hand reports `mode`; returns the seconds it took or -1.
  double WaitForMode(msg::HandMode mode, double timeout) {
    const auto begin = Clock::now();
    msg::HandStatus s;
    while (std::chrono::duration<double>(Clock::now() - begin).count() <
           timeout)
      if (statuses_.WaitForData(0.02))
        for (const auto& st : statuses_.Drain())
          if (st.mode() == mode)
            return std::chrono::duration<double>(Clock::now() - begin).count();
    return -1;
  }
  double LidAngle() {
    msg::LidState lid;
    for (int i = 0; i < 50; ++i)
      if (lids_.WaitForData(0.1) && lids_.TakeLatest(&lid)) return lid.angle();
    ADD_FAILURE() << "no lid state";
    return 0;
  }
  bool WaitCommandMatched(double timeout) {
    const auto end = Clock::now() + std::chrono::duration<double>(timeout);
    while (Clock::now() < end) {
      if (commands_.Matched() > 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  void Command(msg::JointCommand& c) { commands_.Write(c); }
  void EStop(bool engaged) {
    msg::EStop e;
    e.header().stamp_ns(NowNs());
    e.header().seq(++estop_seq_);
    e.engaged(engaged);
    e.reason("bridge test");
    estops_.Write(e);
  }

 private:
  DdsParticipant participant_;
  Reader<msg::JointState, msg::JointStatePubSubType> states_;
  Reader<msg::HandStatus, msg::HandStatusPubSubType> statuses_;
  Reader<msg::LidState, msg::LidStatePubSubType> lids_;
  Reader<msg::TactileState, msg::TactileStatePubSubType> tactiles_;
  Writer<msg::JointCommand, msg::JointCommandPubSubType> commands_;
  Writer<msg::EStop, msg::EStopPubSubType> estops_;
  uint64_t estop_seq_ = 0;
};

// Finger joint positions of a state, by name.
inline sim::JointValues Positions(const msg::JointState& s) {
  sim::JointValues q{};
  std::string error;
  EXPECT_TRUE(
      NamedToPolicyOrder(Names(s.name()), s.position(), true, &q, &error))
      << error;
  return q;
}
// Largest joint difference (rad); prints where it is when above 1 mrad.
inline double MaxDifference(const sim::JointValues& a,
                            const sim::JointValues& b) {
  double d = 0;
  int worst = 0;
  for (int j = 0; j < sim::kNumHandJoints; ++j)
    if (std::abs(a[j] - b[j]) > d) d = std::abs(a[j] - b[j]), worst = j;
  if (d > 1e-3)
    std::printf("  largest change %.4f rad at %s\n", d,
                sim::kHandJoints[worst].name);
  return d;
}

// Fastest finger joint speed (rad/s) seen in the states of the next `window`
// seconds: a hand that follows a controller moves at ~1 rad/s; a held one
// comes to rest (it may first yield a little to the lid's spring).
inline double PeakSpeed(Client& client, double window) {
  double peak = 0;
  const auto end = Clock::now() + std::chrono::duration<double>(window);
  msg::JointState s;
  while (Clock::now() < end)
    if (client.State(&s, 1))
      for (int j = 0; j < sim::kNumHandJoints; ++j)
        peak = std::max(peak, std::abs(s.velocity()[j]));
  return peak;
}

}  // namespace t2m::hw

#endif  // T2M_TESTS_HW_DDS_CLIENT_H_
