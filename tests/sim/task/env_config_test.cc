// Env configs: errors name the key, runs configs load, shipped configs load.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/task/env_config.h"

namespace t2m::sim {
namespace {

TEST(EnvConfig, UnknownKeysAndBadValuesNameTheKey) {
  auto error = [](const std::string& yaml,
                  const std::vector<std::string>& sets = {}) {
    try {
      ParseEnvConfig(yaml, sets, "test.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("lid:\n  radius: 0.09\n").find("lid.radius"),
            std::string::npos);
  EXPECT_NE(error("lid:\n  radios: 0.04\n").find("unknown key 'lid.radios'"),
            std::string::npos);
  EXPECT_NE(error("reward:\n  variant: best\n").find("reward.variant"),
            std::string::npos);
  EXPECT_NE(error("control:\n  ema: abc\n").find("control.ema"),
            std::string::npos);
  EXPECT_NE(error("", {"control.substeps=0"}).find("control.substeps"),
            std::string::npos);
  // Was: nested and dotted spellings of one key silently took one.
  EXPECT_EQ(error("task: {version: 2}\ntask.version: 1\n"),
            "test.yaml: key 'task.version' is given twice (as 'task: version' "
            "and as 'task.version'); keep one");
  EXPECT_EQ(error("lid.mass: 0.1\nlid:\n  mass: 0.2\n"),
            "test.yaml: key 'lid.mass' is given twice (as 'lid.mass' and as "
            "'lid: mass'); keep one");
  EXPECT_EQ(error("lid:\n  mass: 0.1\nlid:\n  radius: 0.04\n"),
            "test.yaml: duplicate key 'lid'");
  // Was: 1e-8 Hz passed and overflowed the tick count.
  EXPECT_NE(error("", {"control.policy_rate=1e-8"})
                .find("control.policy_rate = 1e-08 is out of range: expected "
                      "0 (every joint-loop tick) or at least 1 Hz"),
            std::string::npos);
  EXPECT_NE(error("", {"control.episode_seconds=1e300"})
                .find("control.episode_seconds = 1e+300 is out of range"),
            std::string::npos);
  const EnvParams ok =
      ParseEnvConfig("lid:\n  shape: hexagon\nreward:\n  variant: baseline\n",
                     {"lid.radius=0.035"});
  EXPECT_EQ(ok.scene.lid.shape, LidShape::kHexagon);
  EXPECT_EQ(ok.reward.variant, RewardVariant::kBaseline);
  EXPECT_DOUBLE_EQ(ok.scene.lid.radius, 0.035);
}

TEST(EnvConfig, KeysThatAreNotNamesAreInvalidArguments) {
  // Found by tests/fuzz/env_config_fuzzer: yaml-cpp's bad conversion used
  // to escape as another exception type.
  for (const char* text :
       {"\n? :\n", "? [a, b]\n: 1\n", "lid:\n  ? {x: 1}\n  : 2\n"})
    EXPECT_THROW(ParseEnvConfig(text), std::invalid_argument) << text;
}

TEST(EnvConfig, ARunsConfigWithItsPpoSectionIsAnEnvConfig) {
  const EnvParams p = ParseEnvConfig(
      "ppo:\n  num_envs: 4\nlid:\n  radius: 0.035\nvirtual_torque: off\n");
  EXPECT_DOUBLE_EQ(p.scene.lid.radius, 0.035);
  EXPECT_FALSE(p.VirtualTorqueEnabled());
}

TEST(EnvConfig, ForLidAppliesTheShapeLastAndDefaultsWithoutAFile) {
  const EnvParams p = LoadEnvConfigForLid(
      "", {"lid.shape=square", "lid.radius=0.035"}, "hexagon");
  EXPECT_EQ(p.scene.lid.shape, LidShape::kHexagon);
  EXPECT_DOUBLE_EQ(p.scene.lid.radius, 0.035);
  EXPECT_DOUBLE_EQ(p.PolicyDt(), p.scene.timestep * p.control.substeps);
  EXPECT_THROW(LoadEnvConfigForLid("", {}, "octagon"), std::invalid_argument);
}

TEST(EnvConfig, LidShapesAreAListOrACommaSeparatedString) {
  const EnvParams list = ParseEnvConfig(
      "randomization:\n  lid_shapes: [square, hexagon]\n", {}, "t.yaml");
  ASSERT_EQ(list.randomization.lid_shapes.size(), 2u);
  EXPECT_EQ(list.randomization.lid_shapes[1], LidShape::kHexagon);
  const EnvParams set = ParseEnvConfig(
      "", {"randomization.lid_shapes=cylinder,square"}, "t.yaml");
  ASSERT_EQ(set.randomization.lid_shapes.size(), 2u);
  EXPECT_EQ(set.randomization.lid_shapes[0], LidShape::kCylinder);
  EXPECT_TRUE(set.randomization.LidVaries());
  EXPECT_FALSE(EnvParams{}.randomization.LidVaries());
  auto message = [](const std::vector<std::string>& overrides) {
    try {
      ParseEnvConfig("", overrides, "t.yaml");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      message({"randomization.lid_shapes=square,octagon"}).find("octagon"),
      std::string::npos);
  EXPECT_NE(message({"randomization.lid_shapes=square,square"}).find("twice"),
            std::string::npos);
  EXPECT_NE(message({"randomization.lid_radius_min=0.02"})
                .find("randomization.lid_radius_min"),
            std::string::npos);
  EXPECT_NE(message({"randomization.lid_radius_max=0.05"})
                .find("randomization.lid_radius_max"),
            std::string::npos);
  EXPECT_NE(message({"randomization.lid_radius_count=0"})
                .find("randomization.lid_radius_count"),
            std::string::npos);
}

TEST(EnvConfig, ShippedConfigsLoad) {
  for (const char* name :
       {"tac2motion_cylinder", "cpr_rr_cylinder", "crr_rr_cylinder",
        "baseline_cylinder", "tac2motion_square", "tac2motion_hexagon",
        "cpr_rr_square", "cpr_rr_hexagon", "crr_rr_square", "crr_rr_hexagon",
        "baseline_square", "baseline_hexagon", "tac2motion_all_lids",
        "v2/tac2motion_cylinder", "v2/tac2motion_square",
        "v2/tac2motion_hexagon", "v2/baseline_cylinder",
        "v2/tac2motion_all_lids"}) {
    const std::string path =
        std::string(T2M_SOURCE_DIR) + "/configs/" + name + ".yaml";
    EXPECT_NO_THROW(LoadEnvConfig(path)) << path;
    // The v2 configs are the paper's task; the rest stay v1.
    const bool v2 = std::string(name).rfind("v2/", 0) == 0;
    EXPECT_EQ(LoadEnvConfig(path).task_version, v2 ? 2 : 1) << path;
  }
  EXPECT_THROW(LoadEnvConfig("/nonexistent.yaml"), std::invalid_argument);
}

}  // namespace
}  // namespace t2m::sim
