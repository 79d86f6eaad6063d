// The env table gets the generic tests of tests/common/config_fields_checks.h
// (defaults round-trip, ranges enforced with the key named); every reward
// weight and registered lid shape is reachable through the keys; the
// reference lists every key once.
#include "sim/task/env_fields.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "sim/task/env_config.h"
#include "sim/task/reward.h"
#include "tests/common/config_fields_checks.h"

namespace t2m::sim {
namespace {

const common::ConfigFields<EnvParams>::Field* FindField(
    const std::string& key) {
  for (const auto& f : EnvFields().fields())
    if (f.key == key) return &f;
  return nullptr;
}

EnvParams Parse(const std::vector<std::string>& assignments) {
  return ParseEnvConfig("", assignments, "test.yaml");
}

TEST(EnvFields, EveryDefaultRoundTripsThroughSet) {
  testing::ExpectDefaultsRoundTrip<EnvParams>(EnvFields(), Parse);
}

TEST(EnvFields, EveryRangeIsEnforcedWithTheKeyNamed) {
  EXPECT_GT(testing::ExpectRangesEnforced<EnvParams>(EnvFields(), Parse), 60);
}

TEST(EnvFields, EveryRewardWeightAndShapeIsAKey) {
  for (const RewardWeightField& w : RewardWeightFields()) {
    const std::string key = std::string("reward.") + w.key;
    ASSERT_NE(FindField(key), nullptr) << key;
    const EnvParams p = ParseEnvConfig("", {key + "=3.5"});
    EXPECT_EQ(p.reward.*w.weight, 3.5) << key;
  }
  for (const std::string& name : LidShapeNames())
    EXPECT_EQ(
        LidShapeName(ParseEnvConfig("", {"lid.shape=" + name}).scene.lid.shape),
        name);
}

TEST(EnvFields, ReferenceListsEveryKeyOnce) {
  const std::string reference = EnvConfigReference();
  for (const auto& f : EnvFields().fields()) {
    const std::string cell = "| `" + f.key + "` |";
    const size_t at = reference.find(cell);
    if (!f.listed) {
      EXPECT_EQ(at, std::string::npos) << f.key;
      continue;
    }
    ASSERT_NE(at, std::string::npos) << f.key;
    EXPECT_EQ(reference.find(cell, at + 1), std::string::npos) << f.key;
  }
}

}  // namespace
}  // namespace t2m::sim
