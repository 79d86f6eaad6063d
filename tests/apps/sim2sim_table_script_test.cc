// benchmarks/sim2sim_table.py keeps the sim2sim record: a run over some
// realities replaces those rows of its controller and keeps the others, so
// measuring one new reality (e.g. `trained`) loses nothing recorded.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/apps/cli_helpers.h"

namespace t2m {
namespace {

constexpr char kHeader[] =
    "controller,lid,rate_hz,reality,episodes,rs_rad_s,sr,rt_s,rt_n,rejected,"
    "watchdog_trips,dropped_by_link,deadline_misses,physics_resets\n";

TEST(Sim2SimTableScript, ARunOverSomeRealitiesKeepsTheControllersOthers) {
  const std::string dir = Dir() + "/sim2sim_table";
  std::filesystem::create_directories(dir);
  const std::string record = dir + "/record.csv", run = dir + "/run.csv";
  std::ofstream(record) << kHeader
                        << "a_cylinder_s1,cylinder,10,nominal,10,0.46,0.0,,0,"
                           "0,0,0,0,0\n"
                        << "a_cylinder_s1,cylinder,10,coupled,10,0.20,0.0,,0,"
                           "0,0,0,0,0\n"
                        << "b_cylinder_s1,cylinder,10,nominal,10,0.30,0.0,,0,"
                           "0,0,0,0,0\n";
  std::ofstream(run) << kHeader
                     << "a_cylinder_s1,cylinder,10,nominal,10,0.45,0.0,,0,0,"
                        "0,0,0,0\n"
                     << "a_cylinder_s1,cylinder,10,trained,10,0.34,0.6,,0,0,"
                        "0,0,0,0\n";
  const Result r =
      RunCommand({"/usr/bin/python3",
                  std::string(T2M_SOURCE_DIR) + "/benchmarks/sim2sim_table.py",
                  record, run},
                 60, {});
  ASSERT_EQ(r.rc, 0) << r.output;
  const std::string text = Slurp(record);
  EXPECT_NE(text.find("a_cylinder_s1,cylinder,10,coupled,10,0.20"),
            std::string::npos)
      << "kept\n"
      << text;
  EXPECT_NE(text.find("a_cylinder_s1,cylinder,10,trained,10,0.34"),
            std::string::npos)
      << "added\n"
      << text;
  EXPECT_NE(text.find("a_cylinder_s1,cylinder,10,nominal,10,0.45"),
            std::string::npos)
      << "replaced\n"
      << text;
  EXPECT_EQ(text.find("0.46"), std::string::npos) << "the old nominal\n"
                                                  << text;
  EXPECT_NE(text.find("b_cylinder_s1,cylinder,10,nominal,10,0.30"),
            std::string::npos)
      << text;
  EXPECT_NE(r.output.find("**1/3** | **0/1**"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace t2m
