// Distributed training as a user runs it: `train --nproc 2`, ranks started
// by hand with the launch variables, a rank killed mid-run, bad rendezvous
// settings. Real processes on 127.0.0.1.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "rl/distributed/launch_settings.h"
#include "tests/apps/cli_helpers.h"
#include "tests/hw/process.h"

namespace t2m {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Rows(const std::string& csv) {
  std::vector<std::string> rows;
  std::stringstream in(csv);
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  return rows;
}

long LastSteps(const std::string& metrics) {
  const auto rows = Rows(Slurp(metrics));
  if (rows.size() < 2) return -1;
  const std::string& last = rows.back();
  const size_t a = last.find(','), b = last.find(',', a + 1);
  return std::stol(last.substr(a + 1, b - a - 1));
}

TEST(DistributedTrain, TwoRanksWriteOneRunThatResumes) {
  const std::string out = Dir() + "/dist_run";
  std::vector<std::string> args = TinyTrain(out, 128);
  args.insert(args.end(), {"--nproc", "2"});
  Result r = RunCli(args, 180);
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("distributed: 2 ranks"), std::string::npos);
  // 2 ranks × 4 envs × 8 steps = 64 steps per iteration: 2 iterations.
  EXPECT_EQ(LastSteps(out + "/metrics.csv"), 128);
  EXPECT_EQ(Rows(Slurp(out + "/metrics.csv")).size(), 3u);
  EXPECT_NE(Rows(Slurp(out + "/metrics.csv"))[0].find("t_allreduce"),
            std::string::npos);
  args = TinyTrain(out, 256);
  args.insert(args.end(), {"--nproc", "2", "--resume"});
  r = RunCli(args, 180);
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("resumed " + out + "/checkpoint.pt at iteration 2"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(LastSteps(out + "/metrics.csv"), 256);
  // --nproc inside a launched rank would start ranks of ranks.
  r = RunCli(args, 60, {"WORLD_SIZE=2", "RANK=0", "MASTER_ADDR=127.0.0.1"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("drop --nproc"), std::string::npos) << r.output;
}

TEST(DistributedTrain, AKilledRankEndsTheOtherWithAnErrorNamingIt) {
  const std::string out = Dir() + "/dist_kill";
  const int port = rl::distributed::FreeLoopbackPort();
  std::vector<std::string> args = TinyTrain(out, 100000000);
  args.insert(args.begin(), T2M_BINARY);
  auto env = [&](int rank) {
    return std::vector<std::string>{
        "MASTER_ADDR=127.0.0.1", "MASTER_PORT=" + std::to_string(port),
        "WORLD_SIZE=2", "RANK=" + std::to_string(rank), "T2M_DIST_TIMEOUT=20"};
  };
  testing::Process zero(args, Dir() + "/kill_rank0.log", env(0));
  testing::Process one(args, Dir() + "/kill_rank1.log", env(1));
  // Until rank 0 has written a checkpoint (every 2 iterations).
  for (int i = 0; i < 1200 && LastSteps(out + "/metrics.csv") < 320; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_GE(LastSteps(out + "/metrics.csv"), 320)
      << Slurp(Dir() + "/kill_rank0.log");
  one.Kill(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  const int rc = zero.Wait(60);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - killed)
          .count();
  const std::string log = Slurp(Dir() + "/kill_rank0.log");
  EXPECT_EQ(rc, 1) << log;
  EXPECT_LT(seconds, 30.0);  // within the timeout (20 s) and the diagnosis
  EXPECT_NE(log.find("rank 1 stopped responding"), std::string::npos) << log;
  // The last checkpoint stays valid: the run resumes on two ranks.
  const long done = LastSteps(out + "/metrics.csv");
  std::vector<std::string> resume = TinyTrain(out, done + 128);
  resume.insert(resume.end(), {"--nproc", "2", "--resume"});
  const Result r = RunCli(resume, 180);
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("resumed"), std::string::npos) << r.output;
}

// Was: rank 0 aborted with an uncaught gloo::EnforceNotMet at the first
// collective whose size differed.
TEST(DistributedTrain, RanksStartedWithDifferentConfigsNameTheDifference) {
  const std::string out = Dir() + "/dist_mismatch";
  const int port = rl::distributed::FreeLoopbackPort();
  auto env = [&](int rank) {
    return std::vector<std::string>{
        "MASTER_ADDR=127.0.0.1", "MASTER_PORT=" + std::to_string(port),
        "WORLD_SIZE=2", "RANK=" + std::to_string(rank), "T2M_DIST_TIMEOUT=20"};
  };
  std::vector<std::string> zero_args = TinyTrain(out, 128);
  zero_args.insert(zero_args.begin(), T2M_BINARY);
  std::vector<std::string> one_args = TinyTrain(out + "_1", 128);
  one_args.insert(one_args.begin(), T2M_BINARY);
  one_args.insert(one_args.end(), {"--set", "ppo.num_envs=8"});
  testing::Process zero(zero_args, Dir() + "/mismatch0.log", env(0));
  testing::Process one(one_args, Dir() + "/mismatch1.log", env(1));
  EXPECT_EQ(zero.Wait(60), 1);
  EXPECT_EQ(one.Wait(60), 1);
  for (const char* log : {"/mismatch0.log", "/mismatch1.log"}) {
    const std::string text = Slurp(Dir() + log);
    EXPECT_NE(text.find("rank 1 trains another experiment than rank 0 "
                        "(ppo.num_envs: 4 -> 8)"),
              std::string::npos)
        << text;
    EXPECT_EQ(Lines(text), 1) << text;
  }
  EXPECT_FALSE(fs::exists(out + "/checkpoint.pt"));
}

TEST(DistributedTrain, BadRendezvousSettingsAreOneLineEach) {
  const std::string out = Dir() + "/dist_bad";
  const std::string free_port =
      std::to_string(rl::distributed::FreeLoopbackPort());
  struct Case {
    std::vector<std::string> env;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {{"MASTER_ADDR=127.0.0.1", "WORLD_SIZE=2", "RANK=2"},
       "RANK=2 is out of range for WORLD_SIZE=2"},
      {{"MASTER_ADDR=127.0.0.1", "WORLD_SIZE=2"}, "RANK is not set"},
      {{"MASTER_ADDR=127.0.0.1", "WORLD_SIZE=two", "RANK=0"},
       "WORLD_SIZE='two' is not an integer"},
      {{"MASTER_ADDR=127.0.0.1", "MASTER_PORT=" + free_port, "WORLD_SIZE=2",
        "RANK=1", "T2M_DIST_TIMEOUT=1"},
       "cannot reach rank 0's store at 127.0.0.1:" + free_port},
      {{"MASTER_ADDR=127.0.0.1", "MASTER_PORT=" + free_port, "WORLD_SIZE=2",
        "RANK=0", "T2M_DIST_TIMEOUT=1"},
       "rank 1 did not join within 1 s"},
      {{"MASTER_ADDR=127.0.0.1", "WORLD_SIZE=2", "RANK=1",
        "GLOO_SOCKET_IFNAME=nosuchif0"},
       "GLOO_SOCKET_IFNAME=nosuchif0: no such network interface"},
  };
  for (const Case& c : cases) {
    const Result r = RunCli(TinyTrain(out), 60, c.env);
    EXPECT_EQ(r.rc, 1) << c.expected;
    EXPECT_NE(r.output.find(c.expected), std::string::npos)
        << c.expected << " in: " << r.output;
    EXPECT_EQ(Lines(r.output), 1) << r.output;
  }
}

}  // namespace
}  // namespace t2m
