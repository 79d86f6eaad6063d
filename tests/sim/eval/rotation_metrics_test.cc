// RS, RT and SR on constructed lid-angle traces: constant speed, stall,
// reversal, early termination, a revolution just before and just after each
// shape's limit, and the table cells.
#include "sim/eval/rotation_metrics.h"

#include "sim/eval/eval_tables.h"
#include "sim/eval/evaluator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace t2m::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kDt = 1.0 / 60;

// Cumulative rotation after each of `steps` steps at `rate` rad/step.
RotationTrace Constant(double rate, int steps) {
  RotationTrace t;
  for (int i = 1; i <= steps; ++i) t.rotation.push_back(rate * i);
  return t;
}

TEST(RotationMetrics, ConstantSpeed) {
  // 0.01 rad/step: 2π after 629 steps (628.3 rounded up).
  const AgentRotation a = MeasureAgent(Constant(0.01, 1200), 1200, kDt, 100);
  EXPECT_NEAR(a.rs, 0.01, 1e-12);
  EXPECT_EQ(a.steps, 1200);
  EXPECT_NEAR(a.first_revolution_time, 629 * kDt, 1e-12);
  EXPECT_TRUE(a.success);
}

TEST(RotationMetrics, StallGivesNoRevolutionAndAZeroTime) {
  const AgentRotation a = MeasureAgent(Constant(0.0, 600), 600, kDt, 2.5);
  EXPECT_EQ(a.rs, 0.0);
  EXPECT_EQ(a.first_revolution_time, -1);
  EXPECT_FALSE(a.success);
  // A near-stalled agent no longer inflates RT (the old 2π·dt/RS gave 1047 s
  // here): it has no revolution, so RT is over the others only.
  const AgentRotation slow = MeasureAgent(Constant(1e-4, 600), 600, kDt, 2.5);
  const AgentRotation fast = MeasureAgent(Constant(0.05, 600), 600, kDt, 2.5);
  const RotationSummary s = SummarizeAgents({slow, fast});
  EXPECT_EQ(s.rt.count, 1);
  EXPECT_EQ(s.rt.of, 2);
  EXPECT_NEAR(s.rt.mean, fast.first_revolution_time, 1e-12);
  EXPECT_NEAR(s.rs.mean, (1e-4 + 0.05) / 2, 1e-12);
}

TEST(RotationMetrics, ReversalCountsNegativeAndIsKept) {
  // Forward 1 rad, then back 3 rad: RS is negative and the agent is in RS.
  RotationTrace t;
  for (int i = 1; i <= 100; ++i) t.rotation.push_back(0.01 * i);
  for (int i = 1; i <= 300; ++i) t.rotation.push_back(1.0 - 0.01 * i);
  const AgentRotation a = MeasureAgent(t, 400, kDt, 2.5);
  EXPECT_NEAR(a.rs, -2.0 / 400, 1e-12);
  EXPECT_FALSE(a.success);
  const RotationSummary s = SummarizeAgents({a});
  EXPECT_EQ(s.rs.count, 1);  // the old RT/RS code dropped RS ≤ 0 from RT only;
  EXPECT_EQ(s.rt.count, 0);  // RT now simply has no completed revolution
  EXPECT_EQ(FormatMetric(s.rt, 2, true), "–");
}

TEST(RotationMetrics, EarlyTerminationAddsNoRotationAfterwards) {
  // A jittery agent ended by ρ after 5 steps with 0.1 rad: RS is over the
  // evaluation's 600 steps, not its own 5 (which gave 0.02 rad/step).
  const AgentRotation a = MeasureAgent(Constant(0.02, 5), 600, kDt, 2.5);
  EXPECT_EQ(a.steps, 5);
  EXPECT_NEAR(a.rotation, 0.1, 1e-12);
  EXPECT_NEAR(a.rs, 0.1 / 600, 1e-12);
}

TEST(RotationMetrics, RevolutionJustBeforeAndAfterEachShapesLimit) {
  for (LidShape shape : AllLidShapes()) {
    const double limit = SuccessTimeLimit(shape);
    const int limit_steps = static_cast<int>(std::lround(limit / kDt));
    // Reaches 2π exactly on the step that lands on the limit: success.
    const double on_time = kTwoPi / limit_steps + 1e-12;
    const AgentRotation in =
        MeasureAgent(Constant(on_time, 600), 600, kDt, limit);
    EXPECT_NEAR(in.first_revolution_time, limit, 1e-9) << LidShapeName(shape);
    EXPECT_TRUE(in.success) << LidShapeName(shape);
    // One step later: not a success, but RT still counts it.
    const double late = kTwoPi / (limit_steps + 1) + 1e-12;
    const AgentRotation out =
        MeasureAgent(Constant(late, 600), 600, kDt, limit);
    EXPECT_NEAR(out.first_revolution_time, limit + kDt, 1e-9);
    EXPECT_FALSE(out.success) << LidShapeName(shape);
    const RotationSummary s = SummarizeAgents({in, out});
    EXPECT_DOUBLE_EQ(s.sr.mean, 0.5);
    EXPECT_EQ(s.rt.count, 2);
  }
  EXPECT_DOUBLE_EQ(SuccessTimeLimit(LidShape::kCylinder), 2.5);
  EXPECT_DOUBLE_EQ(SuccessTimeLimit(LidShape::kSquare), 5.0);
  EXPECT_DOUBLE_EQ(SuccessTimeLimit(LidShape::kHexagon), 3.5);
}

TEST(RotationMetrics, TrainingSuccessUsesTheShapesLimit) {
  // The trainer's success column used to count a revolution at any time.
  const double cylinder = SuccessTimeLimit(LidShape::kCylinder);
  EXPECT_TRUE(RevolvedWithinLimit(2.0, cylinder));
  EXPECT_FALSE(RevolvedWithinLimit(8.0, cylinder));
  EXPECT_FALSE(RevolvedWithinLimit(-1, cylinder));
  EXPECT_TRUE(RevolvedWithinLimit(4.9, SuccessTimeLimit(LidShape::kSquare)));
}

TEST(RotationMetrics, PaperTableShowsCountsAndDashes) {
  EvalResult turned, stalled;
  turned.label = "cylinder";
  stalled.label = "square";
  std::vector<AgentRotation> a(2), b(2);
  a[0] = MeasureAgent(Constant(0.05, 600), 600, kDt, 2.5);
  a[1] = MeasureAgent(Constant(0.001, 600), 600, kDt, 2.5);
  b[0] = b[1] = MeasureAgent(Constant(0.0, 600), 600, kDt, 5.0);
  const RotationSummary sa = SummarizeAgents(a), sb = SummarizeAgents(b);
  turned.rs = sa.rs, turned.rt = sa.rt, turned.sr = sa.sr;
  stalled.rs = sb.rs, stalled.rt = sb.rt, stalled.sr = sb.sr;
  const std::string table = FormatPaperTable({"m"}, {{turned, stalled}});
  EXPECT_NE(table.find("(1/2)"), std::string::npos) << table;  // RT cylinder
  EXPECT_NE(table.find("| – |"), std::string::npos) << table;  // RT square
  const std::string csv = FormatEvalCsv({"m"}, {{turned, stalled}});
  EXPECT_NE(csv.find("m,square,0,0.000000,0.000000,,,0,0.0000"),
            std::string::npos)
      << csv;
}

TEST(RotationMetrics, TraceCsvHasARowPerAgentAndStep) {
  EvalResult r;
  r.label = "hexagon";
  r.policy_dt = 0.1;
  r.agents.resize(2);
  r.agents[0].lid_rotation = {0.05, 0.125};
  r.agents[1].lid_rotation = {-0.01};  // stopped after one step
  EXPECT_EQ(FormatTraceCsv({r}),
            "shape,agent,step,time_s,lid_rotation\n"
            "hexagon,0,1,0.1000,0.050000\n"
            "hexagon,0,2,0.2000,0.125000\n"
            "hexagon,1,1,0.1000,-0.010000\n");
}

TEST(RotationMetrics, CellsAndErrors) {
  MetricSummary rt = Summarize({1.5, 1.7});
  rt.of = 100;
  EXPECT_EQ(FormatMetric(rt, 2, true), "1.60 ± 0.10 (2/100)");
  EXPECT_EQ(FormatMetric(Summarize({0.0637}), 4), "0.0637 ± 0.0000");
  EXPECT_EQ(FormatMetric(Summarize({}), 4), "n/a");
  EXPECT_THROW(MeasureAgent(Constant(0.01, 10), 5, kDt, 2.5),
               std::invalid_argument);
  EXPECT_THROW(MeasureAgent(Constant(0.01, 5), 0, kDt, 2.5),
               std::invalid_argument);
  EXPECT_THROW(MeasureAgent(Constant(0.01, 5), 5, std::nan(""), 2.5),
               std::invalid_argument);
}

// The paper's RS is rot_score: each step's change clamped to ±0.02 rad.
TEST(RotationMetrics, RotScoreClampsEachStepAsThePaperDoes) {
  // 0.05 rad/step (3 rad/s at 60 Hz): unclamped RS 0.05, rot_score 0.02.
  const AgentRotation fast = MeasureAgent(Constant(0.05, 600), 600, kDt, 2.5);
  EXPECT_NEAR(fast.rs, 0.05, 1e-12);
  EXPECT_NEAR(fast.rot_score, kRotScoreClamp, 1e-12);
  // Below the clamp the two agree.
  const AgentRotation slow = MeasureAgent(Constant(0.01, 600), 600, kDt, 2.5);
  EXPECT_NEAR(slow.rot_score, slow.rs, 1e-12);
  // Backwards steps are clamped too (-0.1 counts -0.02), and an agent that
  // ended early adds nothing after it ended (÷ the evaluation's steps).
  RotationTrace t;
  t.rotation = {0.01, 0.03, -0.07, -0.06};  // +0.01 +0.02 -0.1 +0.01
  const AgentRotation a = MeasureAgent(t, 10, kDt, 2.5);
  EXPECT_NEAR(a.rot_score, (0.01 + 0.02 - 0.02 + 0.01) / 10, 1e-12);
  EXPECT_NEAR(a.rs, -0.06 / 10, 1e-12);
  const RotationSummary s = SummarizeAgents({fast, slow});
  EXPECT_NEAR(s.rot_score.mean, 0.015, 1e-12);
  EXPECT_NEAR(s.rot_score.std, 0.005, 1e-12);
}

// Every table says its task version and gives RS as rot_score.
TEST(RotationMetrics, TablesSayTheTaskAndTheRotScore) {
  EvalResult r;
  r.label = "cylinder";
  r.task_version = 3;
  r.policy_dt = kDt;
  r.steps = 600;
  r.rs = Summarize({0.05});
  r.rot_score = Summarize({0.02});
  r.rt = Summarize({2.1});
  r.sr = Summarize({1.0});
  r.agents.resize(1);
  const std::string table = FormatPaperTable({"m"}, {{r}});
  EXPECT_NE(table.find("Task v3;"), std::string::npos) << table;
  EXPECT_NE(table.find("0.0200 ± 0.0000 (3.00 rad/s)"), std::string::npos)
      << table;
  const std::string csv = FormatEvalCsv({"a long method name"}, {{r}});
  EXPECT_NE(csv.find("rot_score_mean,rot_score_std,task_version,steps\n"),
            std::string::npos);
  EXPECT_NE(csv.find(",0.020000,0.000000,3,600\n"), std::string::npos) << csv;
}

}  // namespace
}  // namespace t2m::sim
