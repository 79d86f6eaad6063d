// The output rule (issue 60): every command that writes refuses a device,
// a FIFO, a folder, one of its own inputs, a run's own files and two
// outputs on one file, with one line and nothing replaced. Real processes
// of the real binary, plus the rule's functions on their own.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/output_paths.h"
#include "apps/run_folder.h"
#include "common/atomic_file.h"
#include "tests/apps/cli_helpers.h"

namespace t2m {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const std::vector<apps::NamedPath>& outputs,
                    const std::vector<apps::NamedPath>& inputs = {}) {
  try {
    apps::CheckOutputs(outputs, inputs);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(OutputRule, SameFileSeesThroughLinksAndDots) {
  const std::string dir = Dir() + "/same";
  fs::create_directories(dir);
  std::ofstream(dir + "/a.csv") << "a";
  fs::remove(dir + "/hard.csv");
  fs::remove(dir + "/soft.csv");
  fs::create_hard_link(dir + "/a.csv", dir + "/hard.csv");
  fs::create_symlink(dir + "/a.csv", dir + "/soft.csv");
  EXPECT_TRUE(apps::SameFile(dir + "/a.csv", dir + "/hard.csv"));
  EXPECT_TRUE(apps::SameFile(dir + "/a.csv", dir + "/soft.csv"));
  EXPECT_TRUE(apps::SameFile(dir + "/./new.csv", dir + "/../same/new.csv"));
  EXPECT_FALSE(apps::SameFile(dir + "/a.csv", dir + "/new.csv"));
}

TEST(OutputRule, TheRuleNamesBothFlags) {
  const std::string dir = Dir() + "/rule";
  fs::create_directories(dir);
  EXPECT_EQ(ErrorOf({{"--csv", dir + "/x.csv"}, {"--trace", dir + "/y.csv"}},
                    {{"--policy", dir + "/p.pt"}}),
            "");
  EXPECT_EQ(ErrorOf({{"--csv", dir + "/x.csv"}, {"--trace", dir + "/x.csv"}}),
            "--csv and --trace are the same file '" + dir +
                "/x.csv': give each output its own file");
  EXPECT_EQ(ErrorOf({{"--out", dir + "/p.pt"}}, {{"--policy", dir + "/p.pt"}}),
            "--out '" + dir +
                "/p.pt' is the command's input (--policy): refusing to "
                "replace it");
  // Not given is not checked.
  EXPECT_EQ(ErrorOf({{"--csv", ""}, {"--trace", ""}}, {{"--policy", ""}}), "");
  EXPECT_NE(ErrorOf({{"--csv", "/dev/null"}}).find("it is a device"),
            std::string::npos);
  EXPECT_EQ(ErrorOf({{"--csv", dir}}), "output '" + dir + "' is a folder");
}

TEST(OutputRule, TheAtomicWriterNeverReplacesADeviceOrAFifo) {
  const std::string fifo = Dir() + "/writer.fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(common::WriteFileAtomically(fifo, "x"), std::runtime_error);
  EXPECT_TRUE(fs::is_fifo(fifo));  // still the FIFO
  EXPECT_THROW(common::WriteFileAtomically("/dev/null", "x"),
               std::runtime_error);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(OutputRule, RunOwnFilesAreTheOnesTrainWrites) {
  const std::string run = Dir() + "/own_run";
  fs::create_directories(run + "/policies");
  for (const char* name : {"config.yaml", "metrics.csv", "policy.pt",
                           "report.html", "policies/policy_100.pt"})
    std::ofstream(run + "/" + name) << "x";
  std::vector<std::string> names;
  for (const apps::NamedPath& f : apps::RunOwnFiles(run))
    names.push_back(fs::path(f.path).filename().string());
  EXPECT_EQ(names, (std::vector<std::string>{"config.yaml", "metrics.csv",
                                             "policy.pt", "policy_100.pt"}));
  EXPECT_TRUE(apps::RunOwnFiles(run + "/missing").empty());
}

// Every command that writes, each with the output that would have replaced
// something; the victim is unchanged after the refusal.
TEST(OutputRule, EveryWritingCommandRefusesWithOneLine) {
  const std::string run = Dir() + "/rule_run";
  {
    const Result r = RunCli(TinyTrain(run, 64), 120);
    ASSERT_EQ(r.rc, 0) << r.output;
  }
  const std::string dir = Dir() + "/rule_cli";
  fs::create_directories(dir);
  const std::string fifo = dir + "/out.fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string config = dir + "/env.yaml";
  std::ofstream(config) << "lid:\n  shape: cylinder\n";
  const std::string policy = run + "/policy.pt";
  const std::string metrics = run + "/metrics.csv";
  const std::string metrics_before = Slurp(metrics);
  const std::string policy_before = Slurp(policy);
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"eval", "--controller", "zero", "--agents", "1", "--steps", "1",
        "--csv", fifo},
       "it is a FIFO"},
      {{"eval", "--controller", "zero", "--agents", "1", "--steps", "1",
        "--trace", "/dev/null"},
       "it is a device"},
      {{"eval", "--controller", "zero", "--agents", "1", "--steps", "1",
        "--csv", dir + "/x.csv", "--trace", dir + "/./x.csv"},
       "--csv and --trace are the same file"},
      {{"eval", "--policy", policy, "--agents", "1", "--steps", "1", "--csv",
        policy},
       "--csv '" + policy + "' is the command's input (--policy)"},
      {{"eval", "--controller", "zero", "--config", config, "--agents", "1",
        "--steps", "1", "--csv", config},
       "is the command's input (--config)"},
      {{"policy", "export", policy, "--out", policy},
       "is the command's input (the policy)"},
      {{"policy", "export", policy, "--out", metrics},
       "is the command's input (the run's metrics.csv)"},
      {{"policy", "convert", policy, "--config", config, "--out", metrics},
       "is the command's input (the run's metrics.csv)"},
      {{"report", run, "--out", metrics},
       "is the command's input (the run's metrics.csv)"},
      {{"report", run, "--out", fifo}, "it is a FIFO"},
      {{"scene", "export", "--out", fifo}, "it is a FIFO"},
      {{"config", "docs", "--out", "/dev/null"}, "it is a device"},
      {{"render", "--controller", "zero", "--config", config, "--out", config},
       "is the command's input (--config)"},
      {{"deploy", "--policy", policy, "--log", policy},
       "is the command's input (--policy)"},
      {{"hwsim", "--config", config, "--summary", config},
       "is the command's input (--config)"},
      {{"gait", "--config", dir + "/gait/demos.csv", "--out", dir + "/gait"},
       "is the command's input (--config)"},
      // Not outputs, but silently ignored before (issue 60).
      {{"eval", "--policy", policy, "--planner-set", "joint_gain=0.1",
        "--agents", "1", "--steps", "1"},
       "--planner-set is for --controller sampling or receding, not a "
       "--policy"},
      {{"eval", "--policy", policy, "--set", "hand.actuation=coupled",
        "--agents", "1", "--steps", "1"},
       "hand.actuation: independent in training, coupled now"},
  };
  fs::create_directories(dir + "/gait");
  std::ofstream(dir + "/gait/demos.csv") << "lid:\n  shape: cylinder\n";
  for (const Case& c : cases) {
    const Result r = RunCli(c.args, 60);
    std::string line;
    for (const std::string& a : c.args) line += a + " ";
    EXPECT_EQ(r.rc, 1) << line << ": " << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << line << r.output;
    EXPECT_EQ(Lines(r.output), 1) << line << r.output;
  }
  EXPECT_EQ(Slurp(metrics), metrics_before);
  EXPECT_EQ(Slurp(policy), policy_before);
  EXPECT_TRUE(fs::is_fifo(fifo));
}

}  // namespace
}  // namespace t2m
