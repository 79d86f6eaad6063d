// One clock on the wire: a bridge config's rates of 0 are the env's (hand
// loop = the env's joint loop, deploy = the policy's rate); a deploy at
// another rate than its policy's is refused unless asked for; hwsim refuses
// a hand loop that is not its env's joint loop.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>

#include "hw/bridge_config.h"
#include "hw/deploy_node.h"
#include "hw/sim_hand_node.h"
#include "sim/task/env_config.h"

namespace t2m::hw {
namespace {

sim::EnvParams Task(int version) {
  return sim::ParseEnvConfig("task: {version: " + std::to_string(version) +
                             "}");
}

TEST(Clock, ZeroRatesAreTheEnvs) {
  const BridgeConfig defaults;
  EXPECT_EQ(defaults.hand.rate, 0);
  EXPECT_EQ(defaults.deploy.rate, 0);
  const BridgeConfig v3 = ResolveDeployRates(defaults, Task(3), false);
  EXPECT_NEAR(v3.deploy.rate, 60, 1e-9);
  EXPECT_NEAR(v3.hand.rate, 60, 1e-9);
  const BridgeConfig v2 = ResolveDeployRates(defaults, Task(2), false);
  EXPECT_NEAR(v2.deploy.rate, 10, 1e-9);
  EXPECT_NEAR(v2.hand.rate, 60, 1e-9);
  // Resolving twice changes nothing.
  EXPECT_EQ(ResolveDeployRates(v2, Task(2), false).deploy.rate, v2.deploy.rate);
}

TEST(Clock, ADeployAtAnotherRateThanThePolicysIsRefusedUnlessAsked) {
  BridgeConfig config;
  config.deploy.rate = 10;
  try {
    ResolveDeployRates(config, Task(3), false);
    FAIL() << "a 60 Hz policy deployed at 10 Hz";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "deploy: deploy.rate 10 Hz, but the policy acts at 60 Hz (the "
              "rate it trained at); leave deploy.rate at 0 (the policy's) or "
              "pass --allow-rate-mismatch");
  }
  EXPECT_DOUBLE_EQ(ResolveDeployRates(config, Task(3), true).deploy.rate, 10);
  EXPECT_DOUBLE_EQ(ResolveDeployRates(config, Task(2), false).deploy.rate, 10);
}

TEST(Clock, HwsimRefusesAHandLoopThatIsNotTheEnvsJointLoop) {
  BridgeConfig config;
  config.hand.rate = 100;
  const std::atomic<bool> stop{true};
  try {
    RunSimHand(config, Task(3), SimHandOptions{}, stop);
    FAIL() << "hwsim ran a 100 Hz loop on a 60 Hz joint loop";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("hwsim: hand.rate 100"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("set hand.rate: 0"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace t2m::hw
