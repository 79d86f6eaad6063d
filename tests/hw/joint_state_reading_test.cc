#include "hw/joint_state_reading.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "hw/joint_map.h"

namespace t2m::hw {
namespace {

// A hand's state as the real driver lists it: alphabetical, wrist included;
// finger joint j at position 0.01 (j + 1), velocity 10x that, set point
// 0.02 (j + 1).
msg::JointState AlphabeticalState() {
  std::vector<std::string> names = StateJointNames();
  std::sort(names.begin(), names.end());
  msg::JointState s;
  for (const std::string& n : names) {
    const int j = FingerJointIndex(n);
    const double v = j >= 0 ? 0.01 * (j + 1) : 9.0;  // 9: a wrist joint
    s.name().emplace_back(n);
    s.position().push_back(v);
    s.velocity().push_back(10 * v);
    s.target().push_back(2 * v);
  }
  return s;
}

TEST(JointStateReading, ReadsPositionsAndVelocitiesInPolicyOrder) {
  sim::JointValues q{}, qd{};
  ReadJointState(AlphabeticalState(), &q, &qd);
  for (int j = 0; j < sim::kNumHandJoints; ++j) {
    EXPECT_DOUBLE_EQ(q[j], 0.01 * (j + 1)) << sim::kHandJoints[j].name;
    EXPECT_DOUBLE_EQ(qd[j], 0.1 * (j + 1)) << sim::kHandJoints[j].name;
  }
}

TEST(JointStateReading, AStateMissingAJointIsAnErrorNamingIt) {
  msg::JointState s = AlphabeticalState();
  const auto at = std::find_if(s.name().begin(), s.name().end(),
                               [](const auto& n) { return n == "rh_THJ5"; });
  ASSERT_NE(at, s.name().end());
  const size_t i = at - s.name().begin();
  s.name().erase(at);
  s.position().erase(s.position().begin() + i);
  s.velocity().erase(s.velocity().begin() + i);
  sim::JointValues q{}, qd{};
  try {
    ReadJointState(s, &q, &qd);
    FAIL() << "a state without rh_THJ5 was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rh_THJ5"), std::string::npos)
        << e.what();
  }
}

TEST(JointStateReading, TargetsStartAtTheHandsSetPoints) {
  sim::JointValues measured{};
  measured.fill(-1.0);
  const sim::JointValues start = StartTargets(AlphabeticalState(), measured);
  for (int j = 0; j < sim::kNumHandJoints; ++j)
    EXPECT_DOUBLE_EQ(start[j], 0.02 * (j + 1)) << sim::kHandJoints[j].name;
}

// A hand that sends no set points, or not one for every joint: the targets
// start where the joints are measured.
TEST(JointStateReading, WithoutSetPointsTargetsStartAtTheMeasuredPositions) {
  sim::JointValues measured{};
  for (int j = 0; j < sim::kNumHandJoints; ++j) measured[j] = -0.03 * j;
  msg::JointState none = AlphabeticalState();
  none.target().clear();
  EXPECT_EQ(StartTargets(none, measured), measured);
  msg::JointState short_by_one = AlphabeticalState();
  short_by_one.target().pop_back();
  EXPECT_EQ(StartTargets(short_by_one, measured), measured);
}

}  // namespace
}  // namespace t2m::hw
