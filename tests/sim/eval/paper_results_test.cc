// The paper's table as data: the committed file holds the paper's table
// (cells and its printed averages), and a damaged file is named with its line.
#include "sim/eval/paper_results.h"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>

namespace t2m::sim {
namespace {

TEST(PaperResults, TheCommittedFileGivesThePapersAverages) {
  const auto results = ReadPaperResults(std::string(T2M_SOURCE_DIR) +
                                        "/benchmarks/paper_results.csv");
  ASSERT_EQ(results.size(), 16u);  // 4 methods x (3 shapes + avg)
  // Each printed average is within 0.01 of the mean of the printed cells
  // (the paper truncates: CRR+RR SR 0.32 for a mean of 0.327).
  std::map<std::string, double> mean_sr, avg_sr;
  for (const PaperResult& r : results) {
    if (r.shape == "avg")
      avg_sr[r.method] = r.sr;
    else
      mean_sr[r.method] += r.sr / 3;
  }
  ASSERT_EQ(avg_sr.size(), 4u);
  for (const auto& [method, sr] : avg_sr)
    EXPECT_NEAR(sr, mean_sr[method], 0.01);
  EXPECT_DOUBLE_EQ(avg_sr["Tac2Motion"], 0.74);
  EXPECT_DOUBLE_EQ(avg_sr["Baseline"], 0.26);
  const std::string table = FormatPaperResults(results);
  EXPECT_NE(
      table.find("| Tac2Motion | 0.0108 / 0.0086 / 0.0094 / 0.0096 | "
                 "2.36 / 5.26 / 3.28 / 3.63 | 0.78 / 0.72 / 0.73 / 0.74 |"),
      std::string::npos)
      << table;
}

TEST(PaperResults, WithoutAnAvgRowTheAverageIsTheMean) {
  const std::string table = FormatPaperResults(ParsePaperResults(
      "method,shape,rs,rt,sr\nA,cylinder,0.1,1,0.5\nA,square,0.2,2,0.5\n"
      "A,hexagon,0.3,3,0.2\n",
      "p"));
  EXPECT_NE(table.find("| A | 0.1 / 0.2 / 0.3 / 0.2 | 1 / 2 / 3 / 2 | "
                       "0.5 / 0.5 / 0.2 / 0.4 |"),
            std::string::npos)
      << table;
}

TEST(PaperResults, DamagedFilesAreNamedWithTheLine) {
  const std::string header = "method,shape,rs,rt,sr\n";
  try {
    ParsePaperResults(header + "A,cylinder,0.1,2,0.5\nB,square,x,2,0.5\n",
                      "paper.csv");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "paper.csv line 3: 'x' is not a non-negative number");
  }
  EXPECT_THROW(ParsePaperResults("method,rs\n", "p"), std::invalid_argument);
  EXPECT_THROW(ParsePaperResults(header + "A,cylinder,0.1,2\n", "p"),
               std::invalid_argument);
  EXPECT_THROW(ParsePaperResults(header + "A,cylinder,-1,2,0.5\n", "p"),
               std::invalid_argument);
  EXPECT_THROW(ParsePaperResults(header, "p"), std::invalid_argument);
  EXPECT_THROW(ReadPaperResults("/no/such/paper.csv"), std::invalid_argument);
}

}  // namespace
}  // namespace t2m::sim
