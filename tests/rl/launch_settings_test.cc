// The launch variables of a distributed run (torchrun's and SLURM's), read
// through an injected getenv: what wins, and one-line errors naming the
// variable.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>

#include "error_of.h"
#include "rl/distributed/launch_settings.h"

namespace t2m::rl::distributed {
namespace {

using Env = std::map<std::string, std::string>;

LaunchSettings Read(const Env& env) {
  return ReadLaunchSettings([&env](const char* name) -> const char* {
    const auto it = env.find(name);
    return it == env.end() ? nullptr : it->second.c_str();
  });
}

TEST(LaunchSettings, NoVariablesIsOneProcess) {
  const LaunchSettings s = Read({});
  EXPECT_FALSE(s.distributed());
  EXPECT_EQ(s.world_size, 1);
  EXPECT_EQ(s.rank, 0);
}

TEST(LaunchSettings, ReadsTorchrunAndSlurmConventions) {
  LaunchSettings s = Read({{"MASTER_ADDR", "10.0.0.5"},
                           {"MASTER_PORT", "1234"},
                           {"WORLD_SIZE", "4"},
                           {"RANK", "3"},
                           {"LOCAL_RANK", "1"}});
  EXPECT_EQ(s.master_addr, "10.0.0.5");
  EXPECT_EQ(s.master_port, 1234);
  EXPECT_EQ(s.world_size, 4);
  EXPECT_EQ(s.rank, 3);
  EXPECT_EQ(s.local_rank, 1);
  s = Read({{"MASTER_ADDR", "node1"},
            {"SLURM_NTASKS", "8"},
            {"SLURM_PROCID", "5"},
            {"SLURM_LOCALID", "1"}});
  EXPECT_EQ(s.world_size, 8);
  EXPECT_EQ(s.rank, 5);
  EXPECT_EQ(s.local_rank, 1);
  // torchrun's variables win over SLURM's.
  s = Read({{"MASTER_ADDR", "a"},
            {"WORLD_SIZE", "2"},
            {"RANK", "1"},
            {"SLURM_NTASKS", "8"},
            {"SLURM_PROCID", "5"}});
  EXPECT_EQ(s.world_size, 2);
  EXPECT_EQ(s.rank, 1);
}

TEST(LaunchSettings, BadValuesAreOneLineNamingTheVariable) {
  const Env base = {{"MASTER_ADDR", "127.0.0.1"}, {"WORLD_SIZE", "2"}};
  auto with = [&](Env extra) {
    for (const auto& [k, v] : base) extra.emplace(k, v);
    return ErrorOf([&] { Read(extra); });
  };
  EXPECT_NE(
      with({{"RANK", "2"}}).find("RANK=2 is out of range for WORLD_SIZE=2"),
      std::string::npos);
  EXPECT_NE(with({{"RANK", "-1"}}).find("RANK=-1"), std::string::npos);
  EXPECT_NE(with({{"RANK", "one"}}).find("RANK='one' is not an integer"),
            std::string::npos);
  EXPECT_NE(with({}).find("RANK is not set"), std::string::npos);
  EXPECT_NE(
      with({{"RANK", "0"}, {"MASTER_PORT", "70000"}}).find("MASTER_PORT=70000"),
      std::string::npos);
  EXPECT_NE(ErrorOf([] {
              Read({{"WORLD_SIZE", "0"}});
            }).find("WORLD_SIZE=0"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] {
              Read({{"WORLD_SIZE", "2"}, {"RANK", "1"}});
            }).find("MASTER_ADDR is not set"),
            std::string::npos);
  EXPECT_NE(with({{"RANK", "0"}, {"T2M_DIST_TIMEOUT", "-3"}})
                .find("T2M_DIST_TIMEOUT"),
            std::string::npos);
}

}  // namespace
}  // namespace t2m::rl::distributed
