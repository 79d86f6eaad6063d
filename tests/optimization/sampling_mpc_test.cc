// The sampling MPC: the env put in a measured state, the planner's rollouts
// on it (cost improving over iterations, the plan shifting, deadlines,
// thread-count independence) and the controller closing the loop in eval,
// reproducibly.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "optimization/gait/gait_nlp.h"
#include "optimization/sampling/sampling_controller.h"
#include "optimization/sampling/sampling_planner.h"
#include "optimization/tracking/gait_controller.h"
#include "sim/eval/evaluator.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/env_config.h"

namespace t2m::optimization {
namespace {

class SamplingMpcTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    env_ = new sim::EnvParams(sim::ParseEnvConfig("", {}));
    assembly_ = new sim::EnvAssembly(
        *env_,
        sim::MakeTactileEncoder("pooled", env_->scene.taxels_per_finger));
    GaitNlpParams nlp;
    nlp.knots = 20;
    const auto solved = SolveGait(assembly_->scene(), DefaultGait(), nlp);
    ASSERT_TRUE(solved.ok()) << solved.solver_message;
    gait_ = new GaitTrajectory(solved.trajectory);
  }
  static void TearDownTestSuite() {
    delete gait_;
    delete assembly_;
    delete env_;
  }
  // An env 0.5 s into the gait (the lid turning, fingers on the rim), and
  // the gait controller as it stands there.
  static std::unique_ptr<sim::LidEnv> EnvIntoTheGait(GaitController& gait) {
    auto env = assembly_->MakeEnv();
    env->Reset(3);
    gait.Reset(sim::ControlContextFor(env->params()));
    std::vector<double> obs(env->layout().obs_dim);
    double action[sim::kNumHandJoints];
    for (int t = 0; t < 30; ++t) {
      env->ObservationDouble(obs.data());
      gait.Act(env->layout(), obs.data(), action);
      env->Step(action);
    }
    return env;
  }
  SamplingPlanner MakePlanner(const SamplingParams& p) const {
    return SamplingPlanner(assembly_->scene(), PlanningEnvParams(*env_, 0),
                           assembly_->encoder(), assembly_->pregrasp(), p);
  }
  static sim::EnvParams* env_;
  static sim::EnvAssembly* assembly_;
  static GaitTrajectory* gait_;
};
sim::EnvParams* SamplingMpcTest::env_ = nullptr;
sim::EnvAssembly* SamplingMpcTest::assembly_ = nullptr;
GaitTrajectory* SamplingMpcTest::gait_ = nullptr;

TEST_F(SamplingMpcTest, AMeasuredStateIsTheStateAndRollsOutTheSame) {
  GaitController gait(*gait_, assembly_->pregrasp());
  const auto source = EnvIntoTheGait(gait);
  const sim::MeasuredState s = source->CurrentState();
  EXPECT_GT(s.lid_angle - source->lid_start_angle(), 0.05)
      << "the gait has turned the lid";
  const sim::EnvParams planning = PlanningEnvParams(*env_, 0);
  sim::LidEnv a(assembly_->scene(), planning, assembly_->encoder(),
                assembly_->pregrasp());
  sim::LidEnv b(assembly_->scene(), planning, assembly_->encoder(),
                assembly_->pregrasp());
  a.SetMeasuredState(s);
  const sim::MeasuredState back = a.CurrentState();
  for (int i = 0; i < sim::kNumHandJoints; ++i) {
    EXPECT_DOUBLE_EQ(back.joint_position[i], s.joint_position[i]);
    EXPECT_DOUBLE_EQ(back.joint_velocity[i], s.joint_velocity[i]);
    EXPECT_DOUBLE_EQ(back.target[i], s.target[i]);
    EXPECT_DOUBLE_EQ(back.smoothed_action[i], s.smoothed_action[i]);
    EXPECT_DOUBLE_EQ(back.command[i], s.command[i]);
  }
  EXPECT_DOUBLE_EQ(back.lid_angle, s.lid_angle);
  EXPECT_DOUBLE_EQ(back.lid_velocity, s.lid_velocity);
  EXPECT_EQ(a.metrics().steps, 0);
  // b was somewhere else first; from the same state both step alike.
  b.Reset(11);
  b.SetMeasuredState(s);
  double action[sim::kNumHandJoints];
  for (int t = 0; t < 10; ++t) {
    for (int i = 0; i < sim::kNumHandJoints; ++i)
      action[i] = 0.5 * std::sin(0.3 * t + i);
    const sim::StepResult ra = a.Step(action), rb = b.Step(action);
    EXPECT_EQ(ra.lid_delta, rb.lid_delta);
    EXPECT_EQ(ra.reward.total, rb.reward.total);
  }
  EXPECT_EQ(a.CurrentState().lid_angle, b.CurrentState().lid_angle);
}

TEST_F(SamplingMpcTest, CemImprovesTheCostOverIterationsOnAFixedState) {
  GaitController gait(*gait_, assembly_->pregrasp());
  const auto source = EnvIntoTheGait(gait);
  SamplingParams p;
  p.iterations = 5;
  p.rollouts = 10;
  p.elites = 3;
  p.horizon = 6;
  p.noise_std = 0.5;
  SamplingPlanner planner = MakePlanner(p);
  const PlanReport report = planner.Plan(source->CurrentState(), &gait, 0);
  ASSERT_EQ(report.best_cost.size(), 5u);
  for (size_t i = 1; i < report.best_cost.size(); ++i)
    EXPECT_LE(report.best_cost[i], report.best_cost[i - 1]);
  EXPECT_LT(report.best_cost.back(), report.start_cost - 0.01)
      << "start " << report.start_cost << ", best " << report.best_cost.back();
  EXPECT_LT(report.best_cost.back(), report.best_cost.front());
  EXPECT_EQ(report.rollouts, 50);
  EXPECT_EQ(report.dropped, 0);
  EXPECT_FALSE(report.late);
}

TEST_F(SamplingMpcTest, PlansAreTheSameOnAnyThreadCountAndAfterReset) {
  GaitController gait(*gait_, assembly_->pregrasp());
  const auto source = EnvIntoTheGait(gait);
  const sim::MeasuredState s = source->CurrentState();
  SamplingParams p;
  p.rollouts = 8;
  p.horizon = 4;
  SamplingPlanner one = MakePlanner(p);
  p.threads = 2;
  SamplingPlanner two = MakePlanner(p);
  const PlanReport a = one.Plan(s, &gait, 0);
  const PlanReport b = two.Plan(s, &gait, 0);
  EXPECT_EQ(a.best_cost, b.best_cost);
  one.Reset();
  const PlanReport c = one.Plan(s, &gait, 0);
  EXPECT_EQ(a.best_cost, c.best_cost);
  for (int i = 0; i < sim::kNumHandJoints; ++i)
    EXPECT_EQ(one.first_step()[i], two.first_step()[i]);
}

TEST_F(SamplingMpcTest, TheHorizonShiftsByOneStep) {
  GaitController gait(*gait_, assembly_->pregrasp());
  const auto source = EnvIntoTheGait(gait);
  SamplingParams p;
  p.rollouts = 6;
  p.horizon = 3;
  p.noise_std = 0.8;
  SamplingPlanner planner = MakePlanner(p);
  planner.Plan(source->CurrentState(), &gait, 0);
  const std::vector<double> before(
      planner.first_step(), planner.first_step() + planner.action_size());
  planner.Shift();
  const double* after = planner.first_step();
  constexpr int n = sim::kNumHandJoints;
  bool moved = false;
  for (int i = 0; i < 2 * n; ++i) {
    EXPECT_EQ(after[i], before[i + n]);
    moved |= before[i] != 0;
  }
  EXPECT_TRUE(moved) << "the best candidate was a perturbation";
  for (int i = 2 * n; i < 3 * n; ++i) EXPECT_EQ(after[i], 0) << "residual";
}

TEST_F(SamplingMpcTest, KnotsInterpolateAndShiftAlongTheSpline) {
  GaitController gait(*gait_, assembly_->pregrasp());
  const auto source = EnvIntoTheGait(gait);
  SamplingParams p;
  p.rollouts = 6;
  p.horizon = 5;
  p.knots = 3;  // at steps 0, 2, 4
  p.noise_std = 0.8;
  SamplingPlanner planner = MakePlanner(p);
  ASSERT_EQ(planner.action_size(), 3 * sim::kNumHandJoints);
  constexpr int n = sim::kNumHandJoints;
  std::vector<double> knots(3 * n);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < n; ++j) knots[k * n + j] = k + 0.01 * j;
  double out[n];
  planner.StepAt(knots.data(), 1, out);
  EXPECT_DOUBLE_EQ(out[0], 0.5);
  planner.StepAt(knots.data(), 3, out);
  EXPECT_DOUBLE_EQ(out[5], 1.5 + 0.05);
  planner.StepAt(knots.data(), 4, out);
  EXPECT_DOUBLE_EQ(out[0], 2.0);
  planner.Plan(source->CurrentState(), &gait, 0);
  const std::vector<double> before(planner.first_step(),
                                   planner.first_step() + 3 * n);
  double step1[n], step3[n];
  planner.StepAt(before.data(), 1, step1);
  planner.StepAt(before.data(), 3, step3);
  planner.Shift();
  const double* after = planner.first_step();
  for (int j = 0; j < n; ++j) {
    EXPECT_NEAR(after[j], step1[j], 1e-12);      // knot 0: old step 1
    EXPECT_NEAR(after[n + j], step3[j], 1e-12);  // knot 1: old step 3
    // knot 2 (step 4 → old step 5): half way from the last knot to zero
    EXPECT_NEAR(after[2 * n + j], 0.5 * before[2 * n + j], 1e-12);
  }
}

TEST_F(SamplingMpcTest, ACoarserPlanningModelHasItsOwnSceneAndTimestep) {
  const sim::EnvParams coarse = PlanningEnvParams(*env_, 0, 1);
  EXPECT_EQ(coarse.control.substeps, 1);
  EXPECT_DOUBLE_EQ(coarse.scene.timestep,
                   env_->scene.timestep * env_->control.substeps);
  EXPECT_DOUBLE_EQ(coarse.PolicyDt(), env_->PolicyDt());
  const auto same =
      PlanningScene(assembly_->shared_scene(), PlanningEnvParams(*env_, 0));
  EXPECT_EQ(same.get(), &assembly_->scene());
  const auto own = PlanningScene(assembly_->shared_scene(), coarse);
  EXPECT_NE(own.get(), &assembly_->scene());
  EXPECT_NEAR(own->model()->opt.timestep, coarse.scene.timestep, 1e-9);
  GaitController gait(*gait_, assembly_->pregrasp());
  const auto source = EnvIntoTheGait(gait);
  SamplingParams p;
  p.rollouts = 4;
  p.iterations = 1;
  SamplingPlanner planner(*own, coarse, assembly_->encoder(),
                          assembly_->pregrasp(), p);
  const PlanReport r = planner.Plan(source->CurrentState(), &gait, 0);
  EXPECT_EQ(r.rollouts, 4);
  EXPECT_TRUE(std::isfinite(r.best_cost.back()));
  // The prediction moved the lid on as the gait does (opening direction).
  EXPECT_GT(planner.predicted().lid_angle, source->CurrentState().lid_angle);
}

TEST_F(SamplingMpcTest, ABudgetDropsTheRolloutsItCannotStart) {
  GaitController gait(*gait_, assembly_->pregrasp());
  const auto source = EnvIntoTheGait(gait);
  SamplingParams p;
  p.rollouts = 20;
  SamplingPlanner planner = MakePlanner(p);
  const PlanReport r = planner.Plan(source->CurrentState(), &gait, 1e-7);
  EXPECT_TRUE(r.late);
  EXPECT_GE(r.rollouts, 1);  // the current plan always runs
  EXPECT_EQ(r.rollouts + r.dropped, 20);
  EXPECT_GT(r.dropped, 0);
}

TEST(SamplingSettings, BadSettingsAreOneLineErrors) {
  EXPECT_EQ(ParseSamplingSettings({"rollouts=32", "nominal=previous"}).rollouts,
            32);
  auto message = [](const std::vector<std::string>& s) {
    try {
      ParseSamplingSettings(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({"rolouts=3"}), "--planner-set: unknown key 'rolouts'");
  EXPECT_NE(message({"rollouts=1"}).find("rollouts"), std::string::npos);
  EXPECT_NE(message({"horizon"}).find("expected key=value"), std::string::npos);
  EXPECT_NE(message({"nominal=policy"}).find("expected gait or previous"),
            std::string::npos);
  EXPECT_NE(message({"rollouts=4", "elites=5"}).find("must not exceed"),
            std::string::npos);
  EXPECT_NE(message({"noise_std=.nan"}).find("not a finite number"),
            std::string::npos);
  EXPECT_NE(message({"knots=1"}).find("knots (1) must be 0"),
            std::string::npos);
  EXPECT_EQ(message({"horizon=3", "knots=6"}), "no error");  // one per step
}

TEST_F(SamplingMpcTest, ClosedLoopBeatsItsGaitAndIsReproducible) {
  SamplingParams p;
  p.rollouts = 8;
  p.horizon = 4;
  p.iterations = 1;
  p.noise_std = 0.6;
  const sim::EnvParams planning = PlanningEnvParams(*env_, 0);
  auto factory = [&](bool sampling) -> sim::ControllerFactory {
    return [&, sampling]() -> std::unique_ptr<sim::Controller> {
      GaitController gait(*gait_, assembly_->pregrasp());
      if (!sampling) return std::make_unique<GaitController>(gait);
      return std::make_unique<SamplingController>(
          assembly_->shared_scene(), planning, assembly_->encoder(),
          assembly_->pregrasp(), gait, p, false);
    };
  };
  sim::EvalParams eval;
  eval.agents = 2;
  eval.steps = 150;
  eval.threads = 2;
  const sim::EvalResult a = sim::Evaluate(*assembly_, factory(true), eval);
  const sim::EvalResult b = sim::Evaluate(*assembly_, factory(true), eval);
  const sim::EvalResult open = sim::Evaluate(*assembly_, factory(false), eval);
  for (int i = 0; i < 2; ++i)
    EXPECT_EQ(a.agents[i].rotation, b.agents[i].rotation);
  EXPECT_GT(a.rs.mean, open.rs.mean)
      << "sampling " << a.rs.mean << " vs gait " << open.rs.mean;
  // Its own account of the run.
  SamplingController probe(assembly_->shared_scene(), planning,
                           assembly_->encoder(), assembly_->pregrasp(),
                           GaitController(*gait_, assembly_->pregrasp()), p,
                           false);
  probe.Reset(sim::ControlContextFor(*env_));
  auto env = assembly_->MakeEnv();
  env->Reset(1);
  std::vector<double> obs(env->layout().obs_dim);
  double action[sim::kNumHandJoints];
  for (int t = 0; t < 20; ++t) {
    env->ObservationDouble(obs.data());
    probe.Observe(sim::SimulatedFeedback(env->scene(), env->data()));
    probe.Act(env->layout(), obs.data(), action);
    for (double v : action) ASSERT_TRUE(v >= -1 && v <= 1);
    env->Step(action);
  }
  EXPECT_EQ(probe.stats().plans, 20);
  EXPECT_EQ(probe.stats().rollouts, 160);
  EXPECT_EQ(probe.stats().late, 0);
  EXPECT_GE(probe.stats().improvement, 0);
  EXPECT_NE(probe.Summary().find("20 plans (0 late)"), std::string::npos)
      << probe.Summary();
  // A broken reading plans nothing and moves nothing; the next one plans.
  env->ObservationDouble(obs.data());
  obs[env->layout().joint_position.offset + 3] = std::nan("");
  probe.Act(env->layout(), obs.data(), action);
  for (double v : action) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(probe.stats().skipped, 1);
  EXPECT_EQ(probe.stats().plans, 20);
  env->ObservationDouble(obs.data());
  probe.Act(env->layout(), obs.data(), action);
  EXPECT_EQ(probe.stats().plans, 21);
  for (double v : action) EXPECT_TRUE(std::isfinite(v));
  EXPECT_NE(probe.Summary().find("1 skipped (non-finite measurement)"),
            std::string::npos)
      << probe.Summary();
}

}  // namespace
}  // namespace t2m::optimization
