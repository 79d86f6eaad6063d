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
    ParseEnvConfig("task: {version: 9}", {}, "my.yaml");
    FAIL() << "version 9 accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_NE(what.find("my.yaml: task.version 9: expected one of 1 ("),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("3 (the paper's simulation"), std::string::npos)
        << what;
  }
  EXPECT_THROW(ParseEnvConfig("task: {versoin: 2}"), std::invalid_argument);
}

// v3, the paper's simulation: 60 Hz, 1000-step episodes, v2's cap and
// tactile, and of the randomization only the appendix's three.
TEST(TaskVersion, V3IsThePapersSimulation) {
  const EnvParams p = ParseEnvConfig("task: {version: 3}");
  EXPECT_EQ(p.task_version, 3);
  EXPECT_EQ(LatestTaskVersion(), 3);
  EXPECT_NEAR(p.PolicyRate(), 60.0, 1e-9);
  EXPECT_EQ(p.TicksPerPolicyStep(), 1);
  EXPECT_EQ(p.control.substeps, 2);
  EXPECT_DOUBLE_EQ(p.scene.timestep, 1.0 / 120);
  EXPECT_EQ(p.MaxEpisodeSteps(), 1000);
  EXPECT_DOUBLE_EQ(p.control.ema, 0.75);
  EXPECT_DOUBLE_EQ(p.control.action_scale, 0.1);
  // v2's cap and sensing.
  EXPECT_DOUBLE_EQ(p.scene.lid.friction_loss, 0.1);
  EXPECT_DOUBLE_EQ(p.scene.lid.brake_torque, 0.003);
  EXPECT_DOUBLE_EQ(p.scene.lid.max_speed, 3.0);
  EXPECT_EQ(p.tactile.observation, TactileObservation::kContact);
  EXPECT_DOUBLE_EQ(p.tactile.epsilon, 0.005);
  EXPECT_DOUBLE_EQ(p.termination_distance, 0.06);
  // The appendix's three randomizations, and nothing else.
  const RandomizationParams& r = p.randomization;
  EXPECT_TRUE(r.action_noise);
  EXPECT_DOUBLE_EQ(r.action_noise_std, 0.2);
  EXPECT_TRUE(r.joint_noise);
  EXPECT_DOUBLE_EQ(r.joint_noise_std, 0.4);
  EXPECT_TRUE(r.lid_friction);
  EXPECT_DOUBLE_EQ(r.lid_friction_min, 0.9);
  EXPECT_DOUBLE_EQ(r.lid_friction_max, 1.5);
  EXPECT_FALSE(r.DynamicsVary());
  EXPECT_FALSE(r.ObservationDelayedOrNoisy());
  EXPECT_EQ(r.action_latency, 0);
  EXPECT_EQ(r.action_drop, 0);
  // Every value of its file has a source and is shown as listed.
  for (const TaskVersion& v : TaskVersions())
    for (const TaskDefault& d : v.own) {
      EXPECT_FALSE(d.source.empty()) << d.key;
      if (v.version == 3) {
        EXPECT_EQ(Show(p, d.key), d.value) << d.key;
      }
    }
}

// Episodes are seconds: a change of rate keeps their length.
TEST(TaskVersion, EpisodesAreSecondsAtAnyRate) {
  const EnvParams v2 = ParseEnvConfig("task: {version: 2}");
  EXPECT_EQ(v2.MaxEpisodeSteps(), 200);  // 20 s at 10 Hz
  const EnvParams fast =
      ParseEnvConfig("task: {version: 2}", {"control.policy_rate=60"});
  EXPECT_EQ(fast.MaxEpisodeSteps(), 1200);  // the same 20 s at 60 Hz
  EXPECT_EQ(fast.StepsIn(10), 600);
  EXPECT_EQ(fast.StepsIn(1e-9), 1);  // at least one step
  EXPECT_THROW(ParseEnvConfig("", {"control.episode_seconds=0"}),
               std::invalid_argument);
  EXPECT_THROW(ParseEnvConfig("", {"control.max_episode_steps=100"}),
               std::invalid_argument);  // the old key is gone, not ignored
}

TEST(TaskVersion, AMalformedVersionFileNamesItself) {
  EXPECT_THROW(ParseTaskVersion("version: 4\nbase: 3\n", "v4.yaml"),
               std::invalid_argument);
  try {
    ParseTaskVersion(
        "version: 4\nbase: 3\nname: x\ndefaults:\n  - {key: a, value: b, "
        "source: ''}\n",
        "v4.yaml");
    FAIL() << "a default without a source accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "v4.yaml: a has no source");
  }
}

TEST(TaskVersion, APolicyKeepsItsInterfaceOnAnotherTask) {
  const EnvParams v1 = ParseEnvConfig("");
  EnvParams v2 = ParseEnvConfig("task: {version: 2}");
  ASSERT_NE(FirstInterfaceDifference(v1, v2), "");
  const int v2_steps = v2.MaxEpisodeSteps();
  AdoptPolicyInterface(v1, v2);
  EXPECT_EQ(FirstInterfaceDifference(v1, v2), "");
  // The episode keeps its 20 s at the adopted 60 Hz: 6x the steps.
  EXPECT_DOUBLE_EQ(v2.control.episode_seconds, 20.0);
  EXPECT_EQ(v2.MaxEpisodeSteps(), 6 * v2_steps);
  EXPECT_DOUBLE_EQ(v2.scene.lid.friction_loss, 0.1);  // v2's physics stays
}

}  // namespace
}  // namespace t2m::sim
