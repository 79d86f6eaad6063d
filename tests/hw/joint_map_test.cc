#include "hw/joint_map.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "hw/bridge_config.h"
#include "hw/loop_timer.h"

namespace t2m::hw {
namespace {

sim::JointValues Ramp() {
  sim::JointValues t{};
  for (int j = 0; j < sim::kNumHandJoints; ++j) t[j] = 0.01 * (j + 1);
  return t;
}

TEST(JointMap, MapsByNameNotByPosition) {
  // The real driver lists joints alphabetically, wrist included.
  std::vector<std::string> names = StateJointNames();
  std::sort(names.begin(), names.end());
  const sim::JointValues truth = Ramp();
  std::vector<double> values;
  for (const std::string& n : names) {
    const int j = FingerJointIndex(n);
    values.push_back(j >= 0 ? truth[j] : 99.0);
  }
  sim::JointValues out{};
  std::string error;
  ASSERT_TRUE(NamedToPolicyOrder(names, values, true, &out, &error)) << error;
  EXPECT_EQ(out, truth);
  EXPECT_FALSE(NamedToPolicyOrder(names, values, false, &out, &error));
  EXPECT_NE(error.find("rh_WRJ"), std::string::npos);
}

TEST(JointMap, RealHandCommandsCoupledJ0) {
  const std::vector<std::string> names = CommandJointNames(HandKind::kReal);
  EXPECT_EQ(names.size(), 18u);  // 22 − 4 (J1, J2 → J0 on four fingers)
  EXPECT_NE(std::find(names.begin(), names.end(), "rh_FFJ0"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "rh_FFJ1"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "rh_THJ1"), names.end());
  const sim::JointValues t = Ramp();
  const std::vector<double> v = TargetsToCommand(HandKind::kReal, t);
  const size_t ff0 =
      std::find(names.begin(), names.end(), "rh_FFJ0") - names.begin();
  EXPECT_DOUBLE_EQ(
      v[ff0], t[FingerJointIndex("rh_FFJ1")] + t[FingerJointIndex("rh_FFJ2")]);
  // A simulated hand receiving J0 splits it evenly (J1 <= J2 holds).
  sim::JointValues back{};
  std::string error;
  ASSERT_TRUE(NamedToPolicyOrder(names, v, false, &back, &error)) << error;
  EXPECT_DOUBLE_EQ(back[FingerJointIndex("rh_FFJ1")], v[ff0] / 2);
  EXPECT_DOUBLE_EQ(back[FingerJointIndex("rh_FFJ2")], v[ff0] / 2);
  EXPECT_EQ(CommandJointNames(HandKind::kSimulated).size(), 22u);
}

TEST(JointMap, MissingAndDuplicateJointsAreErrors) {
  std::vector<std::string> names = CommandJointNames(HandKind::kSimulated);
  std::vector<double> values(names.size(), 0.1);
  names[3] = names[2];
  sim::JointValues out{};
  std::string error;
  EXPECT_FALSE(NamedToPolicyOrder(names, values, false, &out, &error));
  EXPECT_NE(error.find("duplicate joint"), std::string::npos) << error;
}

// The one-line error a bridge config gives ("no error" if it parses).
std::string ParseError(const std::string& yaml) {
  try {
    ParseBridgeConfig(yaml);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(BridgeConfig, ParsesAndRejectsBadKeysAndValues) {
  const BridgeConfig c = ParseBridgeConfig(
      "dds: {domain_id: 7}\nhand: {kind: real, rate: 100}\ndeploy: {rate: 20}");
  EXPECT_EQ(c.dds.domain_id, 7);
  EXPECT_EQ(c.hand.kind, HandKind::kReal);
  EXPECT_DOUBLE_EQ(c.deploy.rate, 20);
  EXPECT_TRUE(c.dds.loopback_only);
  EXPECT_NE(
      ParseError("dds: {domian_id: 3}").find("unknown key 'dds.domian_id'"),
      std::string::npos);
  EXPECT_NE(ParseError("dds: {domain_id: 999}").find("dds.domain_id"),
            std::string::npos);
  EXPECT_NE(ParseError("hand: {rate: fast}").find("bad value for 'hand.rate'"),
            std::string::npos);
  EXPECT_NE(
      ParseError("dds: {security: {enabled: true, identity_ca: /nope.pem}}")
          .find("does not exist"),
      std::string::npos);
}

TEST(BridgeConfig, RosAndTactileKeys) {
  const BridgeConfig c = ParseBridgeConfig(
      "deploy: {tactile: kinematic}\n"
      "ros: {master_uri: 'http://robot:11311', controller: lh_trajectory_"
      "controller, joint_prefix: lh_, time_from_start: 0.1}");
  EXPECT_EQ(c.deploy.tactile, TactileSource::kKinematic);
  EXPECT_EQ(c.ros.master_uri, "http://robot:11311");
  EXPECT_EQ(c.ros.controller, "lh_trajectory_controller");
  EXPECT_EQ(c.ros.joint_prefix, "lh_");
  EXPECT_DOUBLE_EQ(c.ros.time_from_start, 0.1);
  EXPECT_EQ(ParseBridgeConfig("").deploy.tactile, TactileSource::kHand);
  EXPECT_NE(ParseError("deploy: {tactile: biotac}").find("hand or kinematic"),
            std::string::npos);
  EXPECT_NE(ParseError("ros: {time_from_start: 0}").find("ros.time_from_start"),
            std::string::npos);
  EXPECT_NE(ParseError("ros: {controller: ''}").find("must not be empty"),
            std::string::npos);
  EXPECT_NE(ParseError("ros: {topic: x}").find("unknown key 'ros.topic'"),
            std::string::npos);
}

TEST(LoopTimer, PercentileByNearestRank) {
  std::vector<double> v = {5, 1, 4, 2, 3, 6, 7, 8, 9, 10};
  EXPECT_DOUBLE_EQ(Percentile(v, 50), 5);
  EXPECT_DOUBLE_EQ(Percentile(v, 99), 10);
  EXPECT_DOUBLE_EQ(Percentile(v, 100), 10);
  EXPECT_DOUBLE_EQ(Percentile({}, 50), 0);
  const LoopStats stats{600, 2, 1e-4, 1e-3, 2e-3};
  EXPECT_EQ(stats.Describe("cycles"),
            "600 cycles, 2 deadline misses, wake-up jitter p50 0.100 ms p99 "
            "1.000 ms max 2.000 ms");
}

}  // namespace
}  // namespace t2m::hw

namespace t2m::hw {
namespace {

TEST(BridgeConfig, ShippedConfigsLoad) {
  const std::string dir = std::string(T2M_SOURCE_DIR) + "/configs/bridge/";
  const BridgeConfig loopback = LoadBridgeConfig(dir + "loopback.yaml");
  EXPECT_TRUE(loopback.dds.loopback_only);
  EXPECT_DOUBLE_EQ(loopback.deploy.rate, 0);  // the policy's own rate
  EXPECT_DOUBLE_EQ(loopback.hand.rate, 0);    // the env's joint loop
  EXPECT_EQ(LoadBridgeConfig(dir + "real_hand.yaml").hand.kind,
            HandKind::kReal);
  const BridgeConfig ros = LoadBridgeConfig(dir + "shadow_ros.yaml");
  EXPECT_EQ(ros.hand.kind, HandKind::kReal);
  EXPECT_EQ(ros.deploy.tactile, TactileSource::kKinematic);
  EXPECT_EQ(ros.ros.controller, "rh_trajectory_controller");
}

}  // namespace
}  // namespace t2m::hw
