// benchmarks/paper_table.sh end to end on a budget of two iterations: a run
// stopped before its first checkpoint starts over (it cannot be resumed), a
// finished run is evaluated and written to the tables (with its reward
// breakdown), and a second call redoes nothing. The real script, trainer and
// evaluation, as a user runs it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/apps/cli_helpers.h"

namespace t2m {
namespace {

namespace fs = std::filesystem;

Result RunScript(const std::string& out) {
  // The script reads configs/ and notebooks/ relative to the repository.
  const std::string command = std::string("cd '") + T2M_SOURCE_DIR +
                              "' && bash benchmarks/paper_table.sh 8192 8192 "
                              "build '" +
                              out + "'";
  // Two calls within the test's 300 s.
  return RunCommand({"/bin/bash", "-c", command}, 140,
                    {std::string("T2M_BIN=") + T2M_BINARY,
                     "T2M_ONLY=tac2motion/cylinder/s1", "T2M_SEEDS=1"});
}

TEST(PaperTableScript,
     RestartsARunStoppedBeforeItsFirstCheckpointAndSkipsFinishedOnes) {
  const std::string out = Dir() + "/paper_table";
  const std::string run = out + "/tac2motion/cylinder/s1";
  fs::remove_all(out);
  // What a stop before the first checkpoint leaves: the metrics header only.
  fs::create_directories(run);
  std::ofstream(run + "/metrics.csv") << "iteration,steps\n";

  const Result first = RunScript(out);
  ASSERT_EQ(first.rc, 0) << first.output;
  EXPECT_NE(first.output.find(
                "tac2motion/cylinder/s1: training to 8192 steps --force"),
            std::string::npos)
      << first.output;
  EXPECT_TRUE(fs::exists(run + "/done"));
  ASSERT_TRUE(fs::exists(run + "/eval.csv"));
  const std::string table = Slurp(out + "/paper_table.csv");
  EXPECT_NE(table.find("cylinder"), std::string::npos) << table;
  // The reward breakdown names the run and the steps it reached.
  const std::string markdown = Slurp(out + "/paper_table.md");
  const auto terms = markdown.find("Reward per step by term");
  ASSERT_NE(terms, std::string::npos) << markdown;
  EXPECT_NE(markdown.find("| tac2motion/cylinder/s1 (0.0M) | ", terms),
            std::string::npos)
      << markdown;

  const auto evaluated = fs::last_write_time(run + "/eval.csv");
  const Result second = RunScript(out);
  ASSERT_EQ(second.rc, 0) << second.output;
  EXPECT_EQ(second.output.find("training to"), std::string::npos)
      << second.output;
  EXPECT_EQ(fs::last_write_time(run + "/eval.csv"), evaluated);
}

}  // namespace
}  // namespace t2m
