// The robustness suite's bands file: every shipped band parses against the
// env's keys; errors name the file, the band and the problem; the table
// counts the bands with SR >= 0.5.
#include "sim/eval/robustness_suite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/task/env_config.h"

namespace t2m::sim {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseRobustnessSuite(yaml, "bands.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Each task version's suite: parses, goes beyond training, and every band's
// overrides are valid keys and values on that task.
TEST(RobustnessSuite, TheShippedSuitesParseWithBandsBeyondTraining) {
  for (const auto& [file, version] :
       {std::pair<std::string, int>{"bands.yaml", 1}, {"bands_v2.yaml", 2}}) {
    const auto bands = LoadRobustnessSuite(std::string(T2M_SOURCE_DIR) +
                                           "/configs/robustness/" + file);
    EXPECT_GE(bands.size(), 20u) << file;
    int beyond = 0;
    for (const RobustnessBand& b : bands) {
      EXPECT_FALSE(b.description.empty()) << b.name;
      beyond += b.in_distribution ? 0 : 1;
      const EnvParams env = ParseEnvConfig(
          "task: {version: " + std::to_string(version) + "}", b.overrides);
      EXPECT_EQ(env.task_version, version) << file << ": " << b.name;
    }
    EXPECT_GE(beyond, 15) << file;
    EXPECT_TRUE(bands.front().in_distribution) << file;
  }
}

TEST(RobustnessSuite, BadBandsAreNamed) {
  EXPECT_EQ(ErrorOf("bands: []"), "bands.yaml: no bands");
  EXPECT_EQ(ErrorOf("nope: 1"), "bands.yaml: expected a list under 'bands'");
  EXPECT_EQ(ErrorOf("bands:\n  - set: [lid.mass=0.1]\n"),
            "bands.yaml: band 1 has no name");
  EXPECT_EQ(ErrorOf("bands:\n  - name: a\n  - name: a\n"),
            "bands.yaml: band 2 (a): the name is used twice");
  EXPECT_EQ(ErrorOf("bands:\n  - name: a\n    sett: []\n"),
            "bands.yaml: band 1 unknown field 'sett'");
  EXPECT_NE(ErrorOf("bands:\n  - name: heavy\n    set: [lid.mas=0.1]\n")
                .find("band 1 (heavy): --set: unknown key 'lid.mas'"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("bands:\n  - name: heavy\n    set: [lid.mass=0.1, "
                    "lid.mass=0.2]\n"),
            "bands.yaml: band 1 (heavy): set: lid.mass is given twice; keep "
            "one");
  EXPECT_NE(ErrorOf("bands:\n  - name: heavy\n    set: [lid.mass=-1]\n")
                .find("lid.mass"),
            std::string::npos);
}

// Was: a band name past the row buffer cut its CSV row and glued the next
// band onto it; a newline in a name broke the table.
TEST(RobustnessSuite, ANameOfAnyLengthKeepsItsRowWhole) {
  std::vector<BandResult> results(2);
  results[0].band.name = std::string(600, 'x');
  results[1].band.name = "next";
  for (BandResult& r : results) {
    r.result.label = "cylinder";
    r.band.in_distribution = true;
  }
  const std::string csv = FormatRobustnessCsv(results, 1.0 / 60);
  const std::string table = FormatRobustnessTable(results, 1.0 / 60);
  EXPECT_NE(csv.find("\n\"" + std::string(600, 'x') + "\",1,cylinder,"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n\"next\",1,cylinder,"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(table.find("| " + std::string(600, 'x') + " | cylinder | yes |"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("bands:\n  - name: \"a\\nb\"\n"),
            "bands.yaml: band 1 has a control character or '|' in its name (a "
            "newline or a tab would break the table and the CSV)");
  EXPECT_NE(ErrorOf("bands:\n  - name: \"a|b\"\n"), "");
}

TEST(RobustnessSuite, TheTableCountsBandsAtOrAboveOneHalf) {
  std::vector<BandResult> results(4);
  const double sr[] = {1.0, 0.5, 0.49, 0.0};
  for (int i = 0; i < 4; ++i) {
    results[i].band.name = "b" + std::to_string(i);
    results[i].result.label = "cylinder";
    results[i].result.sr.mean = sr[i];
  }
  EXPECT_DOUBLE_EQ(FractionAtLeast(results, 0.5), 0.5);
  const std::string table = FormatRobustnessTable(results, 1.0 / 60);
  EXPECT_NE(table.find("Bands with SR >= 0.5: 0.50 (4 bands x lids)"),
            std::string::npos)
      << table;
}

}  // namespace
}  // namespace t2m::sim
