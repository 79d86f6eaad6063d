// The CLI under hostile but realistic use: shell metacharacters in paths,
// replacing or sharing a run folder, resuming a different experiment,
// non-finite config values, signals. Each case checks the exit code and that
// the error is one line naming the problem. Also: `env rollout` gives a
// model-based controller what the simulation knows (the lid angle).
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/apps/cli_helpers.h"
#include "tests/hw/process.h"

namespace t2m {
namespace {

namespace fs = std::filesystem;
using testing::Process;

TEST(Cli, RenderNeverRunsAPathThroughAShell) {
  const std::string marker = Dir() + "/PWNED";
  const std::string hostile = Dir() + "/x'; touch " + marker + "; echo '.mp4";
  Result r = RunCli({"render", "--controller", "scripted", "--steps", "4",
                     "--width", "32", "--height", "32", "--out", hostile});
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_FALSE(fs::exists(marker)) << "the shell ran the path";
  EXPECT_EQ(Lines(r.output), 1) << r.output;
  r = RunCli({"render", "--controller", "scripted", "--steps", "4", "--out",
              Dir() + "/missing/folder/a.mp4"});
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("does not exist"), std::string::npos) << r.output;
  // Spaces and quotes are just characters of a file name.
  const std::string odd = Dir() + "/it's a video.mp4";
  r = RunCli({"render", "--controller", "scripted", "--steps", "4", "--width",
              "32", "--height", "32", "--out", odd});
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_TRUE(fs::exists(odd));
  EXPECT_FALSE(fs::exists(odd + ".partial.mp4"));
}

TEST(Cli, TrainNeverReplacesARunSilently) {
  const std::string out = Dir() + "/run_replace";
  const Result first = RunCli(TinyTrain(out));
  ASSERT_EQ(first.rc, 0);
  // And trains on OpenBLAS: Debian's Ceres target used to put ATLAS first.
  EXPECT_NE(first.output.find("matrix products on "), std::string::npos);
  EXPECT_EQ(first.output.find("atlas"), std::string::npos) << first.output;
  const std::string metrics = Slurp(out + "/metrics.csv");
  Result r = RunCli(TinyTrain(out));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("already holds a run"), std::string::npos)
      << r.output;
  EXPECT_EQ(Lines(r.output), 1) << r.output;
  EXPECT_EQ(Slurp(out + "/metrics.csv"), metrics);  // untouched
  std::vector<std::string> force = TinyTrain(out);
  force.push_back("--force");
  EXPECT_EQ(RunCli(force).rc, 0);
}

TEST(Cli, ResumeRefusesAnotherExperimentButTakesALongerBudget) {
  const std::string out = Dir() + "/run_resume";
  ASSERT_EQ(RunCli(TinyTrain(out)).rc, 0);
  std::vector<std::string> other = TinyTrain(out);
  other.insert(other.end(), {"--resume", "--set", "reward.variant=baseline"});
  Result r = RunCli(other);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("reward.variant"), std::string::npos) << r.output;
  EXPECT_NE(Slurp(out + "/config.yaml").find("tac2motion"), std::string::npos);
  // A policy file is not a checkpoint (it has no optimizer state).
  fs::copy_file(out + "/policy.pt", out + "/checkpoint.pt",
                fs::copy_options::overwrite_existing);
  std::vector<std::string> from_policy = TinyTrain(out, 128);
  from_policy.push_back("--resume");
  r = RunCli(from_policy);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("is a policy file"), std::string::npos) << r.output;
  ASSERT_EQ(RunCli(TinyTrain(out + "_again")).rc, 0);
  fs::copy_file(out + "_again/checkpoint.pt", out + "/checkpoint.pt",
                fs::copy_options::overwrite_existing);
  std::vector<std::string> longer = TinyTrain(out, 128);
  longer.push_back("--resume");
  r = RunCli(longer);
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("128 steps"), std::string::npos) << r.output;
  // --resume of a folder without a run says so.
  std::vector<std::string> none = TinyTrain(Dir() + "/run_empty");
  none.push_back("--resume");
  r = RunCli(none);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("no checkpoint.pt"), std::string::npos) << r.output;
}

TEST(Cli, ASecondTrainerOnTheSameFolderNamesTheFirst) {
  const std::string out = Dir() + "/run_locked";
  Process first(
      [&] {
        std::vector<std::string> a = TinyTrain(out, 100000000);
        a.insert(a.begin(), T2M_BINARY);
        // Periodic checkpoints far apart: the SIGTERM one falls between.
        a.insert(a.end(), {"--set", "ppo.checkpoint_every=100000"});
        return a;
      }(),
      Dir() + "/first.log");
  // Wait until the first one has started writing.
  for (int i = 0; i < 600 && !fs::exists(out + "/metrics.csv"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(out + "/metrics.csv"));
  std::vector<std::string> second = TinyTrain(out);
  second.push_back("--resume");
  const Result r = RunCli(second);
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.output.find("in use by another train (PID"), std::string::npos)
      << r.output;
  // SIGTERM: the first saves and exits 143 (a finished run exits 0).
  first.Kill(SIGTERM);
  EXPECT_EQ(first.Wait(60), 143) << Slurp(Dir() + "/first.log");
  EXPECT_TRUE(fs::exists(out + "/checkpoint.pt"));
  std::vector<std::string> resume = TinyTrain(out, 64);
  resume.insert(resume.end(),
                {"--resume", "--set", "ppo.checkpoint_every=100000"});
  Result resumed = RunCli(resume);
  EXPECT_EQ(resumed.rc, 0) << resumed.output;  // the lock went with it
  // Resuming from a checkpoint between boundaries says it is not exact.
  EXPECT_NE(resumed.output.find("not bit-identical"), std::string::npos)
      << resumed.output;
  // A damaged metrics.csv row is named, not a bare "stol".
  std::ofstream(out + "/metrics.csv", std::ios::app) << "garbage,row\n";
  std::vector<std::string> again = TinyTrain(out, 100000);
  again.push_back("--resume");
  resumed = RunCli(again);
  EXPECT_EQ(resumed.rc, 1);
  EXPECT_NE(resumed.output.find("damaged row 'garbage"), std::string::npos)
      << resumed.output;
}

// Throughput in simulated seconds per wall second (comparable across
// control rates): steps/s × the policy step, in metrics.csv and progress.
TEST(Cli, TrainingReportsSimulatedSecondsPerWallSecond) {
  const std::string out = Dir() + "/run_sim_s";
  std::vector<std::string> args = TinyTrain(out, 64);
  args.insert(args.end(), {"--set", "control.policy_rate=10", "--force"});
  const Result r = RunCli(args);
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find(" sim-s/s)"), std::string::npos) << r.output;
  std::stringstream csv(Slurp(out + "/metrics.csv"));
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  auto cells = [](const std::string& line) {
    std::vector<std::string> v;
    std::stringstream in(line);
    for (std::string c; std::getline(in, c, ',');) v.push_back(c);
    return v;
  };
  const auto names = cells(header), values = cells(row);
  ASSERT_EQ(names.size(), values.size());
  ASSERT_EQ(names.back(), "sim_s_per_s");
  EXPECT_EQ(names[2], "steps_per_s");
  // 10 Hz policy: a tenth of a simulated second per policy step.
  EXPECT_NEAR(std::stod(values.back()), std::stod(values[2]) / 10, 0.06);
  EXPECT_GT(std::stod(values.back()), 0);
}

TEST(Cli, NonFiniteConfigValuesAreOneLineErrors) {
  for (const std::string set :
       {"ppo.init_log_std=.nan", "ppo.entropy_coef=.nan", "lid.friction=.inf",
        "lid.damping=.inf", "init.lid_angle_range=.inf", "reward.rotation=.nan",
        "randomization.action_noise_std=.inf", "termination_distance=.inf",
        "virtual_torque.max_torque=.nan"}) {
    std::vector<std::string> args = TinyTrain(Dir() + "/run_nan");
    args.insert(args.end(), {"--set", set});
    const Result r = RunCli(args);
    EXPECT_EQ(r.rc, 1) << set;
    EXPECT_NE(r.output.find("finite"), std::string::npos)
        << set << ": " << r.output;
    EXPECT_EQ(Lines(r.output), 1) << r.output;
  }
  EXPECT_FALSE(fs::exists(Dir() + "/run_nan/checkpoint.pt"));
}

TEST(Cli, BadInputIsNamedInOneLineBeforeAnyWork) {
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const std::string dup = Dir() + "/dup.yaml";
  std::ofstream(dup) << "lid:\n  radius: 0.04\nlid:\n  radius: 0.03\n";
  const std::vector<Case> cases = {
      {{"frobnicate"}, "unknown command 'frobnicate'"},
      {{"eval", "--controller", "zero", "--lid", "cylinder,,foo"},
       "--lid 'cylinder,,foo': an empty shape name"},
      {{"eval", "--controller", "zero", "--config", Dir()},
       "not a regular file"},
      {{"eval", "--controller", "zero", "--config", dup},
       "duplicate key 'lid'"},
      {{"eval", "--controller", "zero", "--csv", Dir() + "/no/such/x.csv"},
       "does not exist"},
      {{"eval", "--agents", "abc"}, "--agents"},
      {{"env", "rollout", "--seed", "-1"}, "not a non-negative integer"},
      {{"scene", "check", "--seconds", "nan"}, "not a number in"},
      {{"scene", "check", "--seconds", "1e12"}, "not a number in"},
      {{"eval", "--controller", "zero", "--suite", "robustness", "--trace",
        Dir() + "/trace.csv"},
       "--trace: one evaluation only, not a --suite"},
      {{"hwsim", "--duration", "-5"}, "not a number in"},
      {{"hwsim", "--reality", Dir()}, "--reality"},
      {{"estop", "--domain", "231"}, "no hand on DDS domain 231"},
      {{"train", "--config", Dir(), "--out", Dir() + "/run_dir_config"},
       "not a regular file"},
  };
  for (const Case& c : cases) {
    const Result r = RunCli(c.args, 60);
    EXPECT_NE(r.rc, 0) << c.args[0];
    EXPECT_NE(r.output.find(c.expected), std::string::npos)
        << c.expected << " in: " << r.output;
    EXPECT_EQ(Lines(r.output), 1) << r.output;
  }
}

// The MPC replans from the lid angle; in simulation it is measured, as in
// `eval` (estimating it from the pads instead turned the square -0.07 rad
// in 300 steps against 1.06 measured).
TEST(Cli, RolloutGivesTheMpcTheSimulatedLidAngle) {
  const Result r =
      RunCli({"env", "rollout", "--controller", "mpc", "--config",
              std::string(T2M_SOURCE_DIR) + "/configs/tac2motion_cylinder.yaml",
              "--set", "tactile.encoder=pooled", "--envs", "1", "--threads",
              "1", "--steps", "60"});
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("env 0: mpc:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lid measured"), std::string::npos) << r.output;
}

// An empty value is refused in one line, not read as "the default".
TEST(Cli, AnEmptyLidSuiteOrOutputIsRefused) {
  for (const char* option : {"--lid", "--suite", "--trace", "--csv"}) {
    const Result r = RunCli({"eval", "--controller", "scripted", option, ""});
    EXPECT_NE(r.rc, 0) << option;
    EXPECT_NE(r.output.find("an empty value"), std::string::npos)
        << option << ": " << r.output;
    EXPECT_EQ(Lines(r.output), 1) << r.output;
  }
  const Result compare = RunCli({"compare", "--lid", ""});
  EXPECT_NE(compare.rc, 0);
  EXPECT_NE(compare.output.find("an empty value"), std::string::npos);
}

// The default line-up passes the method-name check (no separators).
TEST(Cli, CompareWithItsDefaultsRuns) {
  const std::string out = Dir() + "/compare_defaults";
  // From the source tree, where the line-up's models/ and configs/ are.
  const Result r = RunCommand(
      {"/bin/sh", "-c",
       "cd '" + std::string(T2M_SOURCE_DIR) + "' && exec '" + T2M_BINARY +
           "' compare --lid cylinder --agents 1 --steps 2 --threads 1 --out '" +
           out + "'"},
      600);
  EXPECT_EQ(r.rc, 0) << r.output;
  EXPECT_TRUE(fs::exists(out + "/compare.md")) << r.output;
}

}  // namespace
}  // namespace t2m
