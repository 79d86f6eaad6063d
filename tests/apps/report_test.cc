// The run report's page from a run folder made here: figures, tables,
// escaping, errors; and the CSV reader and chart it is built from.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "apps/report/run_report.h"
#include "apps/report/svg_chart.h"
#include "common/csv_table.h"
#include "common/xml_escape.h"

namespace t2m::apps {
namespace {
namespace fs = std::filesystem;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos;
       at = text.find(what, at + 1))
    ++n;
  return n;
}

void Write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

class RunReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("t2m_report_" +
         std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RunReportTest, EveryCurveEvalTableConfigAndMachineIsOnThePage) {
  Write(dir_ / "metrics.csv",
        "iteration,env_steps,episode_return,mean_reward,rs,r_cpr,r_rr,r_work,"
        "episodes_done,episodes_revolved,wall_s\n"
        "1,100,1.0,0.1,0.01,0.5,2.0,0,0,0,1.5\n"
        "2,200,2.0,0.2,0.02,0.6,2.5,0,4,1,3.0\n"
        "3,300,3.5,0.3,0.04,0.7,3.0,0,4,3,4.5\n");
  Write(dir_ / "eval.csv", "method,shape,rs_mean\nhybrid,cylinder,0.0714\n");
  Write(dir_ / "robustness.csv", "band,sr\nlid_damping_0.15,0.68\n");
  Write(dir_ / "config.yaml", "lid:\n  shape: cylinder  # <not a tag>\n");
  Write(dir_ / "machine.txt", "cpu: AMD EPYC\n");
  const fs::path elsewhere = dir_ / "elsewhere";
  fs::create_directories(elsewhere);
  Write(elsewhere / "sim2sim.csv", "reality,sr\ncoupled,0.00\n");
  ReportSummary summary;
  const std::string html = BuildRunReport(
      dir_.string(), {{(elsewhere / "sim2sim.csv").string()}, {}}, &summary);
  // return, mean reward, RS, success, r_cpr, r_rr (r_work is all zero and
  // has no chart): six figures, each with a drawn line.
  EXPECT_EQ(summary.charts, 6);
  EXPECT_EQ(Count(html, "<svg class=\"chart\""), 6);
  EXPECT_EQ(Count(html, "<polyline"), 6);
  EXPECT_NE(html.find("Reward term cpr"), std::string::npos);
  EXPECT_EQ(html.find("Reward term work"), std::string::npos);
  EXPECT_EQ(summary.tables, 3);
  EXPECT_NE(html.find("<td>coupled</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>0.0714</td>"), std::string::npos);
  EXPECT_NE(html.find("lid_damping_0.15"), std::string::npos);
  EXPECT_NE(html.find("# &lt;not a tag&gt;"), std::string::npos);
  EXPECT_NE(html.find("AMD EPYC"), std::string::npos);
  EXPECT_NE(html.find("<td style=\"text-align:left\">4.5</td>"),
            std::string::npos);  // wall_s of the last row
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"))
      << "the page must not load anything from the network";
}

// Other seeds' curves: an RS and a success chart with one line per seed,
// named by the seed folders; a seed folder that is not a run is an error.
TEST_F(RunReportTest, OtherSeedsAreDrawnBesideThisRun) {
  const std::string log =
      "iteration,env_steps,rs,episodes_done,episodes_revolved\n"
      "1,100,0.01,2,0\n2,200,0.03,2,1\n";
  for (const char* seed : {"s1", "s2", "s3"}) {
    fs::create_directories(dir_ / seed);
    Write(dir_ / seed / "metrics.csv", log);
  }
  ReportSummary alone, with_seeds;
  BuildRunReport((dir_ / "s1").string(), {}, &alone);
  const std::string html = BuildRunReport(
      (dir_ / "s1").string(),
      {{}, {(dir_ / "s2").string(), (dir_ / "s3").string()}}, &with_seeds);
  EXPECT_EQ(with_seeds.charts, alone.charts + 2);
  EXPECT_NE(html.find("RS across seeds"), std::string::npos);
  EXPECT_NE(html.find("Success across seeds"), std::string::npos);
  EXPECT_NE(html.find("s1 (this run)"), std::string::npos);
  // Two charts, each naming a seed in its line title and its legend.
  EXPECT_EQ(Count(html, ">s2<"), 4);
  EXPECT_EQ(Count(html, ">s3<"), 4);
  try {
    BuildRunReport((dir_ / "s1").string(), {{}, {(dir_ / "s4").string()}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "report: '" + (dir_ / "s4").string() + "' is not a run folder");
  }
}

// Was (issue 60): a damaged metrics.csv was charted without a word.
TEST_F(RunReportTest, DamagedRowsAreCountedAndNamedOnThePage) {
  Write(dir_ / "metrics.csv",
        "iteration,env_steps,episode_return\n"
        "1,100,1.0\n"
        "2,2x0,2.0\n"
        "3,300,3.5\n"
        "4,400,n/a\n");
  ReportSummary summary;
  const std::string html = BuildRunReport(dir_.string(), {}, &summary);
  EXPECT_EQ(summary.damaged_rows, 2);
  EXPECT_EQ(summary.first_damaged_line, 3);
  EXPECT_NE(html.find("metrics.csv has 2 damaged row(s) (first at line 3)"),
            std::string::npos);
  Write(dir_ / "metrics.csv", "iteration,env_steps\n1,100\n2,\n");
  BuildRunReport(dir_.string(), {}, &summary);
  EXPECT_EQ(summary.damaged_rows, 0);  // an empty cell is a gap, not damage
}

TEST_F(RunReportTest, NotARunIsOneLineNamingTheFolder) {
  try {
    BuildRunReport(dir_.string());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "report: '" + dir_.string() +
                                         "' holds no metrics.csv (not a "
                                         "training run)");
  }
  EXPECT_THROW(BuildRunReport((dir_ / "none").string()), std::invalid_argument);
  Write(dir_ / "metrics.csv", "");
  EXPECT_THROW(BuildRunReport(dir_.string()), std::invalid_argument);
}

TEST(CsvTable, ShortRowsArePaddedLongRowsAreErrors) {
  const common::CsvTable t = common::ParseCsv("a,b,c\n1,2,3\n4,5\n", "x.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  const std::vector<double> c = t.Numbers(t.Column("c"));
  EXPECT_EQ(c[0], 3);
  EXPECT_TRUE(std::isnan(c[1]));
  EXPECT_EQ(t.Column("d"), -1);
  try {
    common::ParseCsv("a,b\n1,2,3\n", "x.csv");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "'x.csv' line 2: 3 cells, the header has 2");
  }
}

TEST(SvgLineChart, PointsSpanThePlotBoxAndNaNsAreSkipped) {
  ChartSpec spec{"t", "x", "y", {{"s", {0, 1, 2}, {0, NAN, 10}}}, 460, 260};
  const std::string svg = SvgLineChart(spec);
  // Plot box: x 58..440, y 26..220 (margins 58/20/26/40 px).
  EXPECT_NE(svg.find("points=\"58,220 440,26 \""), std::string::npos) << svg;
  spec.series[0].y = {NAN, NAN, NAN};
  EXPECT_NE(SvgLineChart(spec).find("no finite values"), std::string::npos);
  EXPECT_EQ(common::XmlEscape("a<b & \"c\">"),
            "a&lt;b &amp; &quot;c&quot;&gt;");
}

}  // namespace
}  // namespace t2m::apps
