// Realities for hwsim: the YAML files load with clear errors, every shipped
// reality's env keys exist and are in range, the link's ticks round as
// documented, and the delay line delays by exactly its ticks.
#include "hw/reality.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hw/delay_line.h"
#include "sim/task/env_config.h"

namespace t2m::hw {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& text) {
  try {
    LoadReality(WriteTemp("t2m_reality_test.yaml", text));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Reality, EveryShippedRealityLoadsAndItsKeysParse) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::string(T2M_SOURCE_DIR) + "/configs/reality")) {
    const Reality r = LoadReality(entry.path().string());
    EXPECT_FALSE(r.description.empty()) << r.name;
    EXPECT_NO_THROW(ValidateLink(r.link, 60)) << r.name;
    // Unknown or out-of-range env keys throw here, naming the key.
    EXPECT_NO_THROW(sim::ParseEnvConfig("", r.env_overrides)) << r.name;
    ++count;
  }
  EXPECT_GE(count, 10);
}

TEST(Reality, ReadsSetAndLink) {
  const Reality r = LoadReality(WriteTemp("t2m_late.yaml", R"(
description: late and coupled
set:
  hand.actuation: coupled
  lid.mass: 0.09
link:
  command_latency_ms: 33.3
  state_latency_ms: 16.7
  state_rate: 20
  command_drop: 0.1
)"));
  EXPECT_EQ(r.name, "t2m_late");
  EXPECT_FALSE(r.randomize) << "fixed physics unless it says so";
  EXPECT_FALSE(r.sensor_noise) << "exact joints unless it says so";
  ASSERT_EQ(r.env_overrides.size(), 2u);
  EXPECT_EQ(r.env_overrides[0], "hand.actuation=coupled");
  EXPECT_EQ(r.env_overrides[1], "lid.mass=0.09");
  EXPECT_EQ(r.link.CommandDelayTicks(60), 2);
  EXPECT_EQ(r.link.StateDelayTicks(60), 1);
  EXPECT_EQ(r.link.StateEveryTicks(60), 3);
  EXPECT_DOUBLE_EQ(r.link.command_drop, 0.1);
  EXPECT_FALSE(r.link.IsIdeal());
  EXPECT_TRUE(LinkParams{}.IsIdeal());
  EXPECT_EQ(LinkParams{}.StateEveryTicks(60), 1);
}

TEST(Reality, BadFilesSayWhatAndWhere) {
  EXPECT_NE(ErrorOf("set: {lid.mass: 0.1}\n").find("description: required"),
            std::string::npos);
  // Was: a repeated key silently took one, and a wrong set: key surfaced
  // later as a bare "--set" error without the file.
  const std::string path = "/tmp/t2m_reality_test.yaml";
  EXPECT_EQ(ErrorOf("description: x\nset: {lid.mass: 0.1, lid.mass: 0.2}\n"),
            path + ": set: lid.mass: given twice; keep one");
  EXPECT_EQ(ErrorOf("description: x\ndescription: y\n"),
            path + ": description: given twice; keep one");
  EXPECT_EQ(ErrorOf("description: x\nset: {lid.mas: 0.1}\n"),
            path + ": set: unknown key 'lid.mas'");
  EXPECT_EQ(ErrorOf("description: x\nset: {lid.mass: heavy}\n"),
            path + ": set: bad value for 'lid.mass'");
  EXPECT_NE(ErrorOf("description: x\nphysics: 1\n").find("unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf("description: x\nlink: {latency: 3}\n")
                .find("link.latency: unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf("description: x\nlink: {command_drop: lots}\n")
                .find("link.command_drop: expected a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf("description: x\nrandomize: yes please\n")
                .find("randomize: expected true or false, not 'yes please'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("description: x\nsensor_noise: 0.4\n")
                .find("sensor_noise: expected true or false, not '0.4'"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf("description: x\nset: [a, b]\n").find("set: expected a map"),
      std::string::npos);
  EXPECT_NE(ErrorOf("description: [x\n").find("t2m_reality_test.yaml"),
            std::string::npos);
  try {
    LoadReality("/nonexistent/reality.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read"), std::string::npos);
  }
}

TEST(Reality, TheTrainedRealityDrawsTheTrainingPhysicsOverAnIdealLink) {
  const Reality r = LoadReality(std::string(T2M_SOURCE_DIR) +
                                "/configs/reality/trained.yaml");
  EXPECT_TRUE(r.randomize);
  EXPECT_TRUE(r.sensor_noise) << "the env's joint noise, as eval's";
  EXPECT_TRUE(r.env_overrides.empty()) << "the policy's own env";
  EXPECT_TRUE(r.link.IsIdeal());
  const Reality fixed = ParseReality("description: x\nrandomize: false\n", "f");
  EXPECT_FALSE(fixed.randomize);
  EXPECT_TRUE(
      ParseReality("description: x\nsensor_noise: true\n", "n").sensor_noise);
}

TEST(Reality, LinkValuesOutOfRangeAreRefused) {
  LinkParams link;
  link.command_drop = 1.0;  // nothing would ever arrive
  EXPECT_THROW(ValidateLink(link, 60), std::invalid_argument);
  link = {};
  link.state_rate = 120;  // faster than the hand's loop
  EXPECT_THROW(ValidateLink(link, 60), std::invalid_argument);
  link = {};
  link.command_latency_ms = -1;
  EXPECT_THROW(ValidateLink(link, 60), std::invalid_argument);
}

TEST(DelayLine, DelaysByItsTicks) {
  DelayLine<int> line(2);
  EXPECT_EQ(line.Push(1), nullptr);
  EXPECT_EQ(line.Push(2), nullptr);
  ASSERT_NE(line.Push(3), nullptr);
  EXPECT_EQ(*line.Push(4), 2);
  EXPECT_EQ(*line.Push(5), 3);
  DelayLine<int> none(0);
  EXPECT_EQ(*none.Push(7), 7);
  EXPECT_THROW(DelayLine<int>(-1), std::invalid_argument);
}

}  // namespace
}  // namespace t2m::hw
