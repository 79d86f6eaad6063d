// The generic tests every declared config key gets (as crocoddyl's factory
// tests): its default round-trips through --set, a value beyond each end of
// its range is refused with the key named, and every reward weight and
// registered lid shape is reachable through the keys.
#include "sim/task/env_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/task/env_config.h"
#include "sim/task/reward.h"

namespace t2m::sim {
namespace {

const common::ConfigFields<EnvParams>::Field* FindField(
    const std::string& key) {
  for (const auto& f : EnvFields().fields())
    if (f.key == key) return &f;
  return nullptr;
}

std::string ErrorOf(const std::string& assignment) {
  try {
    ParseEnvConfig("", {assignment}, "test.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(EnvFields, EveryDefaultRoundTripsThroughSet) {
  const EnvParams defaults;
  for (const auto& f : EnvFields().fields()) {
    if (!f.listed) continue;
    const std::string shown = f.show(defaults);
    const EnvParams parsed = ParseEnvConfig("", {f.key + "=" + shown});
    EXPECT_EQ(f.show(parsed), shown) << f.key;
  }
}

TEST(EnvFields, EveryRangeIsEnforcedWithTheKeyNamed) {
  int checked = 0;
  for (const auto& f : EnvFields().fields()) {
    if (f.type != "number" && f.type != "integer") continue;
    // The declared range, back from its text: "[a, b]", "(a, b]", "> a", ...
    const std::string& r = f.range;
    std::vector<std::string> outside;
    if (r[0] == '[' || r[0] == '(') {
      const size_t comma = r.find(',');
      const double lo = std::stod(r.substr(1, comma - 1));
      const double hi = std::stod(r.substr(comma + 1));
      outside = {std::to_string(r[0] == '(' ? lo : lo - 1),
                 std::to_string(r.back() == ')' ? hi : hi + 1)};
    } else if (r.rfind(">=", 0) == 0) {
      outside = {std::to_string(std::stod(r.substr(2)) - 1)};
    } else if (r.rfind(">", 0) == 0) {
      outside = {r.substr(2)};
    }
    for (std::string value : outside) {
      if (f.type == "integer")
        value = std::to_string(static_cast<long>(std::floor(std::stod(value))));
      const std::string error = ErrorOf(f.key + "=" + value);
      EXPECT_NE(error.find(f.key), std::string::npos)
          << f.key << "=" << value << " gave '" << error << "'";
      ++checked;
    }
  }
  EXPECT_GT(checked, 60);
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
