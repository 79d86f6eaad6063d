#include "optimization/gait/gait_schedule.h"

#include <gtest/gtest.h>

namespace t2m::optimization {
namespace {

void ExpectThrowWith(const std::string& yaml, const std::string& fragment) {
  try {
    ParseGaitSchedule(yaml);
    FAIL() << "no exception for: " << yaml;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << e.what();
  }
}

TEST(GaitSchedule, ParsesYaml) {
  const GaitSchedule g = ParseGaitSchedule(R"(
name: tripod swap
phases:
  - {name: a, duration: 2, contact: [FF, MF, RF, LF, TH]}
  - {name: b, contact: [RF, LF, TH]}
  - {name: c, contact: [FF, MF, TH]}
  - {name: d, contact: [FF, MF, RF, LF]}
)");
  EXPECT_EQ(g.name, "tripod swap");
  ASSERT_EQ(g.phases.size(), 4u);
  EXPECT_DOUBLE_EQ(g.phases[0].duration, 2.0);
  EXPECT_DOUBLE_EQ(g.phases[1].duration, 1.0);
  EXPECT_FALSE(g.phases[1].contact[0]);
  EXPECT_TRUE(g.phases[1].contact[4]);
}

TEST(GaitSchedule, RejectsBadGaitsWithClearMessages) {
  ExpectThrowWith("phases: [{contact: [FF, XX, TH]}]", "unknown finger 'XX'");
  ExpectThrowWith(
      "phases: [{contact: [FF, MF, RF, LF, TH]}, {name: weak, contact: [FF, "
      "TH]}]",
      "2 fingers hold the lid, need at least 3");
  ExpectThrowWith(
      "phases: [{contact: [FF, MF, RF, LF, TH]}, {contact: [FF, MF, RF, LF]}]",
      "never lets go");
  ExpectThrowWith("phases: [{contact: [FF, MF, RF, LF, TH], duration: -1}]",
                  "duration must be > 0");
  ExpectThrowWith("phasez: []", "'phases' list");
  ExpectThrowWith("phases: [{contact: [FF]}]\nspeed: 3", "unknown key 'speed'");
}

TEST(GaitSchedule, ResolvesHoldStartsAcrossTheCycleBoundary) {
  const KnotSchedule s = ResolveKnots(DefaultGait(), 24);  // 4 knots a phase
  ASSERT_EQ(s.knots, 24);
  const int ff = 0, th = 4;
  // FF repositions in phase 1 (knots 4-7) and holds from knot 8 through the
  // end of the cycle and on into knots 0-3 of the next.
  EXPECT_FALSE(s.contact[5][ff]);
  EXPECT_TRUE(s.contact[8][ff]);
  EXPECT_EQ(s.hold_start[8][ff], 8);
  EXPECT_FALSE(s.hold_wraps[8][ff]);
  EXPECT_EQ(s.hold_start[2][ff], 8);
  EXPECT_TRUE(s.hold_wraps[2][ff]);
  // The thumb repositions last (knots 20-23) and holds from knot 0.
  EXPECT_EQ(s.hold_start[10][th], 0);
  EXPECT_FALSE(s.contact[21][th]);
  for (int k = 0; k < 24; ++k) {
    int holding = 0;
    for (int f = 0; f < sim::kNumFingers; ++f) holding += s.contact[k][f];
    EXPECT_GE(holding, 3) << "knot " << k;
  }
  EXPECT_THROW(ResolveKnots(DefaultGait(), 10), std::invalid_argument);
}

}  // namespace
}  // namespace t2m::optimization

namespace t2m::optimization {
namespace {

TEST(GaitSchedule, TheShippedGaitFileIsTheBuiltInGait) {
  const GaitSchedule file = LoadGaitSchedule(std::string(T2M_SOURCE_DIR) +
                                             "/configs/gaits/default.yaml");
  const GaitSchedule built_in = DefaultGait();
  EXPECT_EQ(file.name, built_in.name);
  ASSERT_EQ(file.phases.size(), built_in.phases.size());
  for (size_t p = 0; p < file.phases.size(); ++p) {
    EXPECT_EQ(file.phases[p].contact, built_in.phases[p].contact) << p;
    EXPECT_DOUBLE_EQ(file.phases[p].duration, built_in.phases[p].duration);
  }
  EXPECT_THROW(LoadGaitSchedule("/nonexistent.yaml"), std::invalid_argument);
}

}  // namespace
}  // namespace t2m::optimization
