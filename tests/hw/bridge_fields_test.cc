// The bridge config's table gets the generic tests every declared config
// table gets (tests/common/config_fields_checks.h).
#include "hw/bridge_fields.h"

#include <gtest/gtest.h>

#include "tests/common/config_fields_checks.h"

namespace t2m::hw {
namespace {

BridgeConfig Parse(const std::vector<std::string>& assignments) {
  std::string yaml;
  for (const std::string& a : assignments) {
    const size_t eq = a.find('=');
    yaml += a.substr(0, eq) + ": " + a.substr(eq + 1) + "\n";
  }
  return ParseBridgeConfig(yaml);
}

TEST(BridgeFields, EveryDefaultRoundTrips) {
  testing::ExpectDefaultsRoundTrip<BridgeConfig>(BridgeFields(), Parse);
}

TEST(BridgeFields, EveryRangeIsEnforcedWithTheKeyNamed) {
  EXPECT_GT(testing::ExpectRangesEnforced<BridgeConfig>(BridgeFields(), Parse),
            15);
}

}  // namespace
}  // namespace t2m::hw
