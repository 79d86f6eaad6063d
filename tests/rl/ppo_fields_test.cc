// The ppo: table gets the generic tests every declared config table gets
// (tests/common/config_fields_checks.h), and the lists keep their checks.
#include <gtest/gtest.h>

#include <stdexcept>

#include "rl/train_config.h"
#include "tests/common/config_fields_checks.h"

namespace t2m::rl {
namespace {

PpoParams Parse(const std::vector<std::string>& assignments) {
  return ParseTrainConfig("", assignments, "test.yaml").ppo;
}

TEST(PpoFields, EveryDefaultRoundTripsThroughSet) {
  testing::ExpectDefaultsRoundTrip<PpoParams>(PpoFields(), Parse);
}

TEST(PpoFields, EveryRangeIsEnforcedWithTheKeyNamed) {
  EXPECT_GT(testing::ExpectRangesEnforced<PpoParams>(PpoFields(), Parse), 30);
}

TEST(PpoFields, LayerListsAndTheMinibatchAreChecked) {
  EXPECT_THROW(Parse({"ppo.actor_hidden=[]"}), std::invalid_argument);
  EXPECT_THROW(Parse({"ppo.critic_hidden=[64, 0]"}), std::invalid_argument);
  EXPECT_THROW(Parse({"ppo.minibatch_size=100000"}), std::invalid_argument);
  EXPECT_EQ(Parse({"ppo.actor_hidden=[64, 32]"}).actor_hidden.size(), 2u);
}

}  // namespace
}  // namespace t2m::rl
