// Task versions: a config without task.version is v1 (the defaults, so old
// policies keep their task); v2 applies the paper's defaults under the
// config's own keys, from the file or --set; an unknown version is one line.
#include "sim/task/task_version.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "sim/task/env_config.h"
#include "sim/task/env_fields.h"
#include "sim/task/policy_interface.h"

namespace t2m::sim {
namespace {

std::string Show(const EnvParams& p, const std::string& key) {
  for (const auto& f : EnvFields().fields())
    if (f.key == key) return f.show(p);
  ADD_FAILURE() << "no key " << key;
  return "";
}

TEST(TaskVersion, WithoutTheKeyAConfigIsV1WithTheDefaults) {
  const EnvParams p = ParseEnvConfig("lid: {radius: 0.04}");
  EXPECT_EQ(p.task_version, 1);
  const EnvParams defaults;
  for (const auto& f : EnvFields().fields())
    if (f.show) {
      EXPECT_EQ(f.show(p), f.show(defaults)) << f.key;
    }
  EXPECT_TRUE(TaskVersionDefaults(1).empty());
}

TEST(TaskVersion, V2SetsEveryListedDefault) {
  const EnvParams p = ParseEnvConfig("task: {version: 2}");
  EXPECT_EQ(p.task_version, 2);
  for (const TaskDefault& d : TaskVersionDefaults(2)) {
    EXPECT_FALSE(d.source.empty()) << d.key;
    // The shown value is the listed one ("[0.8, 1.1]", "10", "contact").
    EXPECT_EQ(Show(p, d.key), d.value) << d.key;
  }
  EXPECT_DOUBLE_EQ(p.PolicyDt(), 0.1);  // 10 Hz: 6 ticks of 1/60 s
  EXPECT_EQ(p.tactile.observation, TactileObservation::kContact);
  EXPECT_DOUBLE_EQ(p.scene.lid.max_speed, 3.0);
}

TEST(TaskVersion, TheConfigsKeysApplyOverTheVersionsDefaults) {
  const EnvParams p =
      ParseEnvConfig("task: {version: 2}\nlid: {friction_loss: 0.05}\n",
                     {"randomization.joint_noise_std=0.1"});
  EXPECT_DOUBLE_EQ(p.scene.lid.friction_loss, 0.05);
  EXPECT_DOUBLE_EQ(p.randomization.joint_noise_std, 0.1);
  EXPECT_DOUBLE_EQ(p.scene.lid.max_speed, 3.0);  // still v2's
}

TEST(TaskVersion, SetOnTheCommandLineOrAsADottedKey) {
  EXPECT_EQ(ParseEnvConfig("", {"task.version=2"}).task_version, 2);
  EXPECT_EQ(ParseEnvConfig("task.version: 2").task_version, 2);
  // The last --set wins, as for any key.
  EXPECT_EQ(
      ParseEnvConfig("task: {version: 2}", {"task.version=1"}).task_version, 1);
  EXPECT_DOUBLE_EQ(
      ParseEnvConfig("task: {version: 2}", {"task.version=1"}).PolicyDt(),
      1.0 / 60);
}

TEST(TaskVersion, AnUnknownVersionIsOneLine) {
  try {
    ParseEnvConfig("task: {version: 3}", {}, "my.yaml");
    FAIL() << "version 3 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "my.yaml: task.version 3: expected 1 (the v1 task) or 2 (the "
              "paper's)");
  }
  EXPECT_THROW(ParseEnvConfig("task: {versoin: 2}"), std::invalid_argument);
}

TEST(TaskVersion, APolicyKeepsItsInterfaceOnAnotherTask) {
  const EnvParams v1 = ParseEnvConfig("");
  EnvParams v2 = ParseEnvConfig("task: {version: 2}");
  ASSERT_NE(FirstInterfaceDifference(v1, v2), "");
  const double episode_s = v2.control.max_episode_steps * v2.PolicyDt();
  AdoptPolicyInterface(v1, v2);
  EXPECT_EQ(FirstInterfaceDifference(v1, v2), "");
  EXPECT_NEAR(v2.control.max_episode_steps * v2.PolicyDt(), episode_s, 1e-9);
  EXPECT_DOUBLE_EQ(v2.scene.lid.friction_loss, 0.1);  // v2's physics stays
}

}  // namespace
}  // namespace t2m::sim
