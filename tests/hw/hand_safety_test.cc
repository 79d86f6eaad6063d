#include "hw/hand_safety.h"

#include <gtest/gtest.h>

#include <cmath>

namespace t2m::hw {
namespace {

constexpr uint64_t kSecond = 1000000000ull;

sim::JointValues Mid() {
  sim::JointValues q{};
  for (int j = 0; j < sim::kNumHandJoints; ++j)
    q[j] = 0.5 * (sim::kHandJoints[j].lower + sim::kHandJoints[j].upper);
  return q;
}

CommandInput Command(uint64_t seq, uint64_t stamp, const sim::JointValues& q) {
  CommandInput c;
  c.seq = seq;
  c.stamp_ns = stamp;
  for (int j = 0; j < sim::kNumHandJoints; ++j) {
    c.names.push_back(sim::kHandJoints[j].name);
    c.positions.push_back(q[j]);
  }
  return c;
}

class HandSafetyTest : public ::testing::Test {
 protected:
  void SetUp() override { safety_.Reset(rest_); }
  sim::JointValues rest_ = Mid();
  HandSafety safety_;
  uint64_t now_ = 100 * kSecond;
};

TEST_F(HandSafetyTest, AcceptsAValidCommandAndStepsTowardItAtMostMaxStep) {
  sim::JointValues goal = rest_;
  goal[1] += 0.25;
  ASSERT_TRUE(safety_.HandleCommand(Command(1, now_, goal), now_, rest_));
  EXPECT_EQ(safety_.mode(), HandMode::kRunning);
  const sim::JointValues& a = safety_.Tick(now_);
  EXPECT_NEAR(a[1], rest_[1] + 0.1, 1e-12);  // limited to max_step
  EXPECT_EQ(safety_.counters().rate_limited, 1u);
  safety_.Tick(now_);
  EXPECT_NEAR(safety_.Tick(now_)[1], goal[1], 1e-12);
}

TEST_F(HandSafetyTest, EachBadCommandIsRejectedCountedAndDoesNotMoveTheHand) {
  std::string why;
  sim::JointValues nan = rest_;
  nan[3] = std::nan("");
  EXPECT_FALSE(safety_.HandleCommand(Command(1, now_, nan), now_, rest_, &why));
  EXPECT_EQ(safety_.counters().rejected_non_finite, 1u);
  CommandInput short_cmd = Command(2, now_, rest_);
  short_cmd.positions.pop_back();
  EXPECT_FALSE(safety_.HandleCommand(short_cmd, now_, rest_, &why));
  EXPECT_NE(why.find("22 names but 21 values"), std::string::npos) << why;
  CommandInput unknown = Command(3, now_, rest_);
  unknown.names[0] = "rh_XXJ9";
  EXPECT_FALSE(safety_.HandleCommand(unknown, now_, rest_, &why));
  EXPECT_NE(why.find("unknown joint 'rh_XXJ9'"), std::string::npos);
  EXPECT_EQ(safety_.counters().rejected_malformed, 2u);
  EXPECT_FALSE(safety_.HandleCommand(Command(4, now_ - kSecond, rest_), now_,
                                     rest_, &why));
  EXPECT_EQ(safety_.counters().rejected_stale, 1u);
  ASSERT_TRUE(safety_.HandleCommand(Command(10, now_, rest_), now_, rest_));
  EXPECT_FALSE(
      safety_.HandleCommand(Command(9, now_, rest_), now_, rest_, &why));
  EXPECT_FALSE(
      safety_.HandleCommand(Command(10, now_, rest_), now_, rest_, &why));
  EXPECT_EQ(safety_.counters().rejected_out_of_order, 2u);
  EXPECT_EQ(safety_.counters().accepted, 1u);
  EXPECT_EQ(safety_.counters().rejected(), 6u);
  const sim::JointValues& a = safety_.Tick(now_);
  for (int j = 0; j < sim::kNumHandJoints; ++j) EXPECT_EQ(a[j], rest_[j]);
}

TEST_F(HandSafetyTest, ClampsSmallExcursionsAndRejectsFarOnes) {
  // Within the 0.05 rad margin: clamped to the limit and executed.
  sim::JointValues near = rest_;
  near[0] = sim::kHandJoints[0].upper + 0.04;  // FFJ4 upper limit 0.349
  ASSERT_TRUE(safety_.HandleCommand(Command(1, now_, near), now_, rest_));
  EXPECT_EQ(safety_.counters().clamped, 1u);
  sim::JointValues a;
  for (int i = 0; i < 20; ++i) a = safety_.Tick(now_);
  EXPECT_DOUBLE_EQ(a[0], sim::kHandJoints[0].upper);
  // 10 rad outside: the whole command is rejected and the hand stays put.
  sim::JointValues wild = rest_;
  wild[3] = sim::kHandJoints[3].upper + 10.0;
  std::string why;
  EXPECT_FALSE(
      safety_.HandleCommand(Command(2, now_, wild), now_, rest_, &why));
  EXPECT_NE(why.find("rh_FFJ1 target"), std::string::npos) << why;
  EXPECT_EQ(safety_.counters().rejected_out_of_range, 1u);
  EXPECT_EQ(safety_.counters().rejected(), 1u);
  const sim::JointValues& b = safety_.Tick(now_);
  EXPECT_DOUBLE_EQ(b[3], a[3]);
  // Below the lower limit too, and a configurable margin.
  sim::JointValues low = rest_;
  low[2] = sim::kHandJoints[2].lower - 0.06;
  EXPECT_FALSE(safety_.HandleCommand(Command(3, now_, low), now_, rest_));
  SafetyParams wide;
  wide.limit_margin = 0.1;
  HandSafety tolerant(wide);
  tolerant.Reset(rest_);
  EXPECT_TRUE(tolerant.HandleCommand(Command(1, now_, low), now_, rest_));
}

TEST_F(HandSafetyTest, UnknownCommandModeIsMalformed) {
  // Another DDS vendor may send mode 7; it must not become a position move.
  CommandInput c = Command(1, now_, rest_);
  c.known_mode = false;
  c.mode_value = 7;
  std::string why;
  EXPECT_FALSE(safety_.HandleCommand(c, now_, rest_, &why));
  EXPECT_EQ(why, "unknown command mode 7");
  EXPECT_EQ(safety_.counters().rejected_malformed, 1u);
  EXPECT_EQ(safety_.mode(), HandMode::kIdle);
}

TEST_F(HandSafetyTest, LastAppliedSeqSurvivesAWatchdogHold) {
  ASSERT_TRUE(safety_.HandleCommand(Command(41, now_, rest_), now_, rest_));
  EXPECT_EQ(safety_.last_applied_seq(), 41u);
  safety_.Tick(now_ + kSecond);  // watchdog: hold
  EXPECT_EQ(safety_.mode(), HandMode::kHolding);
  EXPECT_EQ(safety_.last_applied_seq(), 41u);  // was reset to 0
  // A new commander may restart its sequence after the hold.
  const uint64_t later = now_ + 2 * kSecond;
  EXPECT_TRUE(safety_.HandleCommand(Command(1, later, rest_), later, rest_));
  EXPECT_EQ(safety_.last_applied_seq(), 1u);
}

TEST_F(HandSafetyTest, WatchdogHoldsPositionAfter250ms) {
  sim::JointValues goal = rest_;
  goal[5] += 0.05;
  ASSERT_TRUE(safety_.HandleCommand(Command(1, now_, goal), now_, rest_));
  safety_.Tick(now_ + kSecond / 10);
  EXPECT_EQ(safety_.mode(), HandMode::kRunning);
  const double tracking = safety_.applied()[5];
  sim::JointValues measured = rest_;
  measured[5] += 0.02;
  const sim::JointValues& held = safety_.Tick(now_ + kSecond * 26 / 100);
  EXPECT_EQ(safety_.mode(), HandMode::kHolding);
  EXPECT_EQ(safety_.counters().watchdog_trips, 1u);
  EXPECT_EQ(held[5], tracking);  // keeps the target it was tracking
  EXPECT_EQ(safety_.Tick(now_ + kSecond)[5], tracking);
  // A new commander starts its own sequence and is accepted.
  const uint64_t later = now_ + kSecond;
  EXPECT_TRUE(safety_.HandleCommand(Command(1, later, goal), later, measured));
  EXPECT_EQ(safety_.mode(), HandMode::kRunning);
}

TEST_F(HandSafetyTest, EStopFreezesAndRefusesUntilReset) {
  ASSERT_TRUE(safety_.HandleCommand(Command(1, now_, rest_), now_, rest_));
  sim::JointValues measured = rest_;
  measured[2] += 0.01;
  safety_.HandleEStop(true);
  EXPECT_EQ(safety_.mode(), HandMode::kEStopped);
  sim::JointValues goal = rest_;
  goal[2] += 0.3;
  EXPECT_FALSE(safety_.HandleCommand(Command(2, now_, goal), now_, measured));
  EXPECT_EQ(safety_.counters().rejected_estopped, 1u);
  EXPECT_EQ(safety_.Tick(now_ + kSecond)[2], rest_[2]);  // frozen
  EXPECT_EQ(safety_.mode(), HandMode::kEStopped);        // no watchdog way out
  safety_.HandleEStop(false);
  EXPECT_EQ(safety_.mode(), HandMode::kIdle);
  const uint64_t later = now_ + 2 * kSecond;
  EXPECT_TRUE(safety_.HandleCommand(Command(3, later, goal), later, measured));
  EXPECT_EQ(safety_.mode(), HandMode::kRunning);
}

}  // namespace
}  // namespace t2m::hw
