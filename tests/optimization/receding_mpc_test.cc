// The receding-horizon NLP MPC: the horizon schedule, the problem without
// the closure, the shifted warm start, warm against cold re-solves, the
// hold locator, settings errors, and the controller closing the loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "optimization/gait/gait_nlp.h"
#include "optimization/gait/gait_problem.h"
#include "optimization/gait/hold_locator.h"
#include "optimization/receding/receding_mpc_controller.h"
#include "optimization/receding/receding_params.h"
#include "optimization/receding/receding_solver.h"
#include "sim/eval/evaluator.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_env.h"

namespace t2m::optimization {
namespace {

double WorstViolation(GaitProblem& problem, const std::vector<double>& x) {
  std::vector<double> g(problem.num_constraints()), gl(g.size()), gu(g.size());
  std::vector<double> xl(problem.num_variables()), xu(xl.size());
  problem.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  problem.Constraints(x.data(), g.data());
  double worst = 0;
  for (size_t r = 0; r < g.size(); ++r)
    worst = std::max({worst, gl[r] - g[r], g[r] - gu[r]});
  for (size_t i = 0; i < xl.size(); ++i)
    worst = std::max({worst, xl[i] - x[i], x[i] - xu[i]});
  return worst;
}

GaitHorizon Receding(int phase) {
  GaitHorizon h;
  h.receding = true;
  h.phase = phase;
  return h;
}

class RecedingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = std::make_shared<const sim::Scene>(sim::SceneParams{});
    solver_ = new GaitSolver(*scene_, DefaultGait(), GaitNlpParams{});
    cold_ = new GaitSolveResult(solver_->Solve());
  }
  static void TearDownTestSuite() {
    delete cold_;
    delete solver_;
    scene_.reset();
  }
  // The start of a horizon at `phase` on the cycle as solved: knot 0 from
  // its command, the holds from its pads.
  static GaitStart StartOnCycle(int phase) {
    const GaitTrajectory& c = cold_->trajectory;
    const int knots = c.knots();
    HoldLocator locator(*scene_, c.params);
    GaitStart s;
    s.phase = phase;
    s.lid_angle = c.lid_angle[phase];
    s.has_hand = true;
    s.hand = c.q[phase];
    s.hand_weight = 0.1;
    s.has_held = true;
    for (int f = 0; f < sim::kNumFingers; ++f) {
      s.held.held[f] = c.schedule.contact[phase][f] &&
                       c.schedule.contact[(phase + knots - 1) % knots][f];
      if (s.held.held[f])
        s.held.psi[f] = locator.Psi(c.q[phase], s.lid_angle, f);
    }
    return s;
  }
  static std::shared_ptr<const sim::Scene> scene_;
  static GaitSolver* solver_;
  static GaitSolveResult* cold_;
};
std::shared_ptr<const sim::Scene> RecedingTest::scene_;
GaitSolver* RecedingTest::solver_ = nullptr;
GaitSolveResult* RecedingTest::cold_ = nullptr;

TEST(RecedingKnots, StartsAtThePhaseAndDoesNotWrap) {
  const KnotSchedule cycle = ResolveKnots(DefaultGait(), 24);
  const KnotSchedule h = RecedingKnots(cycle, 8);
  EXPECT_FALSE(h.periodic);
  for (int k = 0; k < 24; ++k)
    EXPECT_EQ(h.contact[k], cycle.contact[(8 + k) % 24]) << k;
  const int thumb = static_cast<int>(sim::Finger::kThumb);
  const int first = static_cast<int>(sim::Finger::kFirst);
  // The thumb holds across knot 0 (from before the horizon); the first
  // finger lands at cycle knot 8, i.e. its hold begins at knot 0.
  EXPECT_TRUE(h.hold_wraps[0][thumb]);
  EXPECT_FALSE(h.hold_wraps[0][first]);
  for (int k = 0; k < 24; ++k)
    for (int f = 0; f < sim::kNumFingers; ++f)
      if (h.contact[k][f]) {
        EXPECT_LE(h.hold_start[k][f], k) << "a hold begins before it is held";
        if (h.hold_wraps[k][f]) {
          EXPECT_EQ(h.hold_start[k][f], 0);
        }
      }
  EXPECT_THROW(RecedingKnots(cycle, 24), std::invalid_argument);
  EXPECT_THROW(RecedingKnots(h, 0), std::invalid_argument);
}

TEST_F(RecedingTest, TheHorizonHasNoClosure) {
  GaitProblem cycle(*scene_, DefaultGait(), GaitNlpParams{});
  GaitProblem horizon(*scene_, DefaultGait(), GaitNlpParams{}, Receding(6));
  EXPECT_EQ(cycle.num_rate_pairs(), 24);
  EXPECT_EQ(horizon.num_rate_pairs(), 23);
  // Δ enters the cycle's wrapping holds and last lid-rate pair; in the
  // horizon only its own row Δ = θ_{K−1} − θ_0.
  const int last_row = horizon.BlockFirstRow(horizon.num_blocks() - 1);
  int delta_entries = 0;
  for (int e = 0; e < horizon.num_jacobian_nonzeros(); ++e)
    if (horizon.JacobianColumns()[e] == horizon.DeltaIndex()) {
      ++delta_entries;
      EXPECT_EQ(horizon.JacobianRows()[e], last_row);
    }
  EXPECT_EQ(delta_entries, 1);
  int cycle_delta = 0;
  for (int e = 0; e < cycle.num_jacobian_nonzeros(); ++e)
    cycle_delta += cycle.JacobianColumns()[e] == cycle.DeltaIndex();
  EXPECT_GT(cycle_delta, 1);
}

TEST_F(RecedingTest, KnotZeroStaysWithinOneKnotOfTheCommand) {
  GaitNlpParams params;
  params.hand_velocity_limits = true;  // 2 rad/s on FFJ3
  GaitProblem horizon(*scene_, DefaultGait(), params, Receding(3));
  sim::JointValues command = cold_->trajectory.q[3];
  horizon.SetStart(0, &command, 0.1);
  std::vector<double> xl(horizon.num_variables()), xu(xl.size());
  std::vector<double> gl(horizon.num_constraints()), gu(gl.size());
  horizon.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  const double dt = params.period / params.knots;
  const int ffj3 = 1, thj5 = 17;
  EXPECT_NEAR(xu[horizon.QIndex(0, ffj3)] - command[ffj3], 2.0 * dt, 1e-12);
  EXPECT_NEAR(command[thj5] - xl[horizon.QIndex(0, thj5)], 4.0 * dt, 1e-12);
  EXPECT_NEAR(JointStepBound(params, thj5), 4.0 * dt, 1e-12);
  params.hand_velocity_limits = false;
  EXPECT_NEAR(JointStepBound(params, ffj3), 5.0 * dt, 1e-12);
}

TEST_F(RecedingTest, TheCycleShiftedOntoAHorizonIsFeasibleOnTheCylinder) {
  ASSERT_TRUE(cold_->ok());
  GaitProblem cycle(*scene_, DefaultGait(), GaitNlpParams{});
  for (int phase : {0, 4, 8, 13}) {
    GaitProblem target(*scene_, DefaultGait(), GaitNlpParams{},
                       Receding(phase));
    const GaitStart s = StartOnCycle(phase);
    target.SetStart(s.lid_angle, &s.hand, s.hand_weight, &s.held);
    const GaitWarmStart shifted = ShiftWarmStart(
        cycle, solver_->last_solution(), target, phase, s.lid_angle);
    EXPECT_LT(WorstViolation(target, shifted.x), 1e-3) << "phase " << phase;
    EXPECT_NEAR(shifted.x[target.ThetaIndex(0)], s.lid_angle, 1e-12);
  }
}

TEST_F(RecedingTest, AWarmReSolveIsFasterThanAColdOneAndTheHorizonShifts) {
  ASSERT_TRUE(cold_->ok());
  RecedingGaitSolver warm(*scene_, cold_->trajectory, solver_->last_solution());
  RecedingGaitSolver cold(*scene_, cold_->trajectory, GaitWarmStart{});
  const GaitStart start = StartOnCycle(4);
  const GaitSolveResult w = warm.Solve(start), c = cold.Solve(start);
  ASSERT_TRUE(w.ok()) << w.solver_message;
  ASSERT_TRUE(c.ok()) << c.solver_message;
  // Faster in Newton iterations (each costs the same; wall time is for
  // benchmarks/receding_resolve, not for a test on a shared machine).
  EXPECT_LT(w.iterations, c.iterations);
  // The horizon's schedule is the cycle's from knot 4 on.
  for (int k = 0; k < w.trajectory.knots(); ++k)
    EXPECT_EQ(w.trajectory.schedule.contact[k],
              cold_->trajectory.schedule.contact[(4 + k) % 24]);
  EXPECT_GT(w.trajectory.rotation, 0.1) << "rad over the horizon";
  // Four knots on: knot 0 is within one knot of the plan's knot 4.
  const GaitTrajectory& plan = w.trajectory;
  GaitStart next = start;
  next.phase = 8;
  next.lid_angle = plan.start_lid_angle + plan.lid_angle[4];
  next.hand = plan.q[4];
  HoldLocator locator(*scene_, plan.params);
  for (int f = 0; f < sim::kNumFingers; ++f) {
    next.held.held[f] =
        plan.schedule.contact[4][f] && plan.schedule.contact[3][f];
    if (next.held.held[f])
      next.held.psi[f] = locator.Psi(plan.q[4], next.lid_angle, f);
  }
  const GaitSolveResult n = warm.Solve(next);
  ASSERT_TRUE(n.ok()) << n.solver_message;
  EXPECT_LT(n.iterations, c.iterations);
  for (int j = 0; j < sim::kNumHandJoints; ++j)
    EXPECT_LE(std::abs(n.trajectory.q[0][j] - plan.q[4][j]),
              JointStepBound(plan.params, j) + 1e-6);
  EXPECT_NEAR(n.trajectory.start_lid_angle + n.trajectory.lid_angle[0],
              next.lid_angle, GaitProblem::kStartLidGive);
  EXPECT_THROW(warm.Solve([] {
    GaitStart bad;
    bad.phase = 24;
    return bad;
  }()),
               std::invalid_argument);
}

TEST(HoldLocator, FindsTheRimPointTheNlpPutThePadOn) {
  sim::SceneParams sp;
  sp.lid.shape = sim::ParseLidShape("square");
  const sim::Scene scene(sp);
  const GaitSolveResult cycle =
      SolveGait(scene, DefaultGait(), GaitNlpParams{});
  ASSERT_TRUE(cycle.ok());
  const GaitTrajectory& t = cycle.trajectory;
  HoldLocator locator(scene, t.params);
  int checked = 0;
  for (int k = 0; k < t.knots(); ++k)
    for (int f = 0; f < sim::kNumFingers; ++f) {
      if (!t.schedule.contact[k][f] || t.schedule.hold_wraps[k][f]) continue;
      const double psi =
          t.contact_angles[f] -
          (t.start_lid_angle + t.lid_angle[t.schedule.hold_start[k][f]]);
      EXPECT_NEAR(
          std::remainder(
              locator.Psi(t.q[k], t.start_lid_angle + t.lid_angle[k], f) - psi,
              2 * M_PI),
          0, 2e-3)
          << "knot " << k << " finger " << f;
      ++checked;
    }
  EXPECT_GT(checked, 40);
}

TEST(RecedingSettings, ParsesAndNamesBadSettings) {
  const RecedingSettings s =
      ParseRecedingSettings({"replan_knots=6", "hand_velocity_limits=true"});
  EXPECT_EQ(s.replan_knots, 6);
  EXPECT_TRUE(s.hand_velocity_limits);
  try {
    ParseRecedingSettings({"replan_knots=0"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("replan_knots"), std::string::npos);
  }
  EXPECT_THROW(ParseRecedingSettings({"horizon=3"}), std::invalid_argument);
  EXPECT_THROW(ParseRecedingSettings({"replan_knots"}), std::invalid_argument);
}

TEST_F(RecedingTest, ClosedLoopTurnsTheLidAndIsReproducible) {
  const sim::EnvParams env = sim::ParseEnvConfig("", {});
  const auto pregrasp = sim::LidEnv::PregraspPose(*scene_, env);
  EXPECT_THROW(RecedingMpcController(scene_, cold_->trajectory,
                                     solver_->last_solution(), pregrasp,
                                     [] {
                                       RecedingMpcParams p;
                                       p.replan_knots = 24;
                                       return p;
                                     }()),
               std::invalid_argument);
  const sim::ControllerFactory factory = [&] {
    return std::unique_ptr<sim::Controller>(
        std::make_unique<RecedingMpcController>(
            scene_, cold_->trajectory, solver_->last_solution(), pregrasp));
  };
  sim::EvalParams eval;
  eval.agents = 1;
  eval.steps = 150;  // 2.5 s: the approach and ~20 re-solves
  eval.threads = 1;
  const std::shared_ptr<const sim::TactileEncoder> encoder =
      sim::MakeTactileEncoder("pooled", env.scene.taxels_per_finger);
  const sim::EnvAssembly assembly(env, encoder);
  const sim::EvalResult a = sim::Evaluate(assembly, factory, eval);
  const sim::EvalResult b = sim::Evaluate(assembly, factory, eval);
  EXPECT_GT(a.agents[0].rotation, 0.5) << "rad in 2.5 s";
  EXPECT_EQ(a.agents[0].rotation, b.agents[0].rotation);
  // Re-solved for real, the horizon advancing with the gait's clock.
  RecedingMpcController probe(scene_, cold_->trajectory,
                              solver_->last_solution(), pregrasp);
  probe.Reset(sim::ControlContextFor(env));
  sim::LidEnv lid_env(*scene_, env, encoder, pregrasp);
  lid_env.Reset(1);
  std::vector<double> obs(lid_env.layout().obs_dim);
  double action[sim::kNumHandJoints];
  for (int t = 0; t < 90; ++t) {
    lid_env.ObservationDouble(obs.data());
    sim::ControlFeedback feedback;
    feedback.lid_angle_known = true;
    feedback.lid_angle = scene_->LidAngle(lid_env.data());
    probe.Observe(feedback);
    probe.Act(lid_env.layout(), obs.data(), action);
    lid_env.Step(action);
  }
  EXPECT_GE(probe.stats().used, 5);
  EXPECT_EQ(probe.stats().late, 0);  // simulation waits for its plans
  EXPECT_EQ(probe.plan_knot() % 4, 0);
  EXPECT_GT(probe.plan_knot(), 0);
  EXPECT_NE(probe.Summary().find("receding mpc:"), std::string::npos);
}

}  // namespace
}  // namespace t2m::optimization
