// The gait NLP converges for the default gait on the cylinder, its solution
// passes the independent check, survives a CSV round trip, and when tracked
// in the environment turns the lid the opening way.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "optimization/gait/gait_check.h"
#include "optimization/gait/gait_nlp.h"
#include "optimization/gait/gait_trajectory.h"
#include "optimization/gait/trajectory_io.h"
#include "optimization/tracking/gait_controller.h"
#include "sim/eval/demo_recorder.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_env.h"

namespace t2m::optimization {
namespace {

class GaitNlpTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new sim::Scene(sim::SceneParams{});
    GaitNlpParams params;
    params.knots = 20;
    result_ = new GaitSolveResult(SolveGait(*scene_, DefaultGait(), params));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete scene_;
  }
  static sim::Scene* scene_;
  static GaitSolveResult* result_;
};
sim::Scene* GaitNlpTest::scene_ = nullptr;
GaitSolveResult* GaitNlpTest::result_ = nullptr;

TEST_F(GaitNlpTest, ConvergesForTheDefaultGaitOnTheCylinder) {
  EXPECT_EQ(result_->solver_message, "Solve_Succeeded");
  EXPECT_EQ(result_->status, SolveStatus::kSolved);
  EXPECT_GT(result_->iterations, 0);
  EXPECT_LT(result_->max_violation, 1e-5);
  EXPECT_GT(result_->trajectory.rotation, 0.2);  // rad per cycle
  EXPECT_EQ(result_->trajectory.knots(), 20);
  EXPECT_DOUBLE_EQ(result_->trajectory.lid_angle[0], 0.0);
}

TEST_F(GaitNlpTest, SolutionSatisfiesEveryConstraintWhenCheckedIndependently) {
  const GaitCheck check = CheckGait(*scene_, result_->trajectory);
  SCOPED_TRACE(check.Describe());
  EXPECT_TRUE(check.Satisfied(result_->trajectory.params, 1e-4));
  EXPECT_LT(check.slip, 1e-4);
  EXPECT_GE(check.swing_margin, -1e-4);
  EXPECT_GE(check.min_holding, 3);
}

TEST_F(GaitNlpTest, CheckCatchesACorruptedTrajectory) {
  GaitTrajectory bad = result_->trajectory;
  bad.q[0][1] += 0.3;  // FF J3 at knot 0 (all hold): the pad leaves the rim
  const GaitCheck check = CheckGait(*scene_, bad);
  EXPECT_FALSE(check.Satisfied(bad.params, 1e-4));
  EXPECT_GT(check.hold_depth_error + check.hold_height_error, 1e-3);
}

TEST_F(GaitNlpTest, TrajectoryCsvRoundTripAndMalformedFiles) {
  const std::string dir = ::testing::TempDir() + "/t2m_gait_io";
  std::filesystem::create_directories(dir);
  WriteTrajectoryCsv(dir + "/trajectory.csv", result_->trajectory);
  const GaitTrajectory back = ReadTrajectoryCsv(dir + "/trajectory.csv");
  ASSERT_EQ(back.knots(), result_->trajectory.knots());
  EXPECT_NEAR(back.rotation, result_->trajectory.rotation, 1e-8);
  EXPECT_NEAR(back.params.period, result_->trajectory.params.period, 1e-12);
  for (int k = 0; k < back.knots(); ++k)
    for (int j = 0; j < sim::kNumHandJoints; ++j)
      EXPECT_NEAR(back.q[k][j], result_->trajectory.q[k][j], 1e-8);
  std::ofstream(dir + "/bad.csv") << "hello\n";
  EXPECT_THROW(ReadTrajectoryCsv(dir + "/bad.csv"), std::runtime_error);
  // Joints far outside their range, time running backwards, a renamed
  // joint column: each is refused with the line that is wrong.
  auto refused = [&](const std::string& contents, const std::string& expected) {
    std::ofstream(dir + "/edited.csv") << contents;
    try {
      ReadTrajectoryCsv(dir + "/edited.csv");
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
          << e.what();
      return;
    }
    ADD_FAILURE() << "accepted; expected: " << expected;
  };
  const std::string good = FormatTrajectoryCsv(result_->trajectory);
  std::string huge = good;  // the last joint of the last knot = 1e300
  const size_t cell = huge.rfind(',') + 1;
  huge.replace(cell, huge.find('\n', cell) - cell, "1e300");
  refused(huge, "outside its range");
  std::string renamed = good;
  renamed.replace(renamed.find("rh_FFJ4"), 7, "rh_XXJ4");
  refused(renamed, "unexpected column names");
  std::string backwards = good;
  {
    // The time of the last knot set to -1.
    const size_t last = backwards.rfind('\n', backwards.size() - 2) + 1;
    const size_t first_comma = backwards.find(',', last);
    const size_t second_comma = backwards.find(',', first_comma + 1);
    backwards.replace(first_comma + 1, second_comma - first_comma - 1, "-1");
  }
  refused(backwards, "must increase");
  std::string phase = good;  // found by the fuzzer: 1e126 as the phase
  {
    const size_t last = phase.rfind('\n', phase.size() - 2) + 1;
    const size_t c1 = phase.find(',', last), c2 = phase.find(',', c1 + 1),
                 c3 = phase.find(',', c2 + 1);
    phase.replace(c2 + 1, c3 - c2 - 1, "1e126");
  }
  refused(phase, "not a phase index");
  std::string text = FormatTrajectoryCsv(result_->trajectory);
  text.replace(text.rfind(','), 1, ",nan,");
  std::ofstream(dir + "/nan.csv") << text;
  try {
    ReadTrajectoryCsv(dir + "/nan.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nan.csv:"), std::string::npos)
        << e.what();
  }
}

TEST_F(GaitNlpTest, TrackedGaitTurnsTheLidTheOpeningWay) {
  const sim::EnvAssembly env(sim::ParseEnvConfig("", {}));
  GaitController controller(result_->trajectory, env.pregrasp(),
                            AtOptimizedSpeed());
  sim::DemoParams demo;
  demo.episodes = 2;
  demo.steps = 300;  // 5 s
  const sim::DemoSummary s = sim::RecordDemos(env, controller, demo);
  EXPECT_EQ(s.rows, 600);
  // Counter-clockwise (opening), at least half a revolution in 5 s.
  EXPECT_GT(s.mean_rotation, 3.14);
  EXPECT_GT(s.mean_return, 0);
}

}  // namespace
}  // namespace t2m::optimization
