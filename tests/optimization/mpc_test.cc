// The MPC's parts: warm-started re-solves of the gait NLP from a measured
// start, the solver thread, the fingertip lid-angle estimate, and the
// controller closing the loop in the environment, reproducibly.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "optimization/gait/gait_check.h"
#include "optimization/gait/gait_trajectory.h"
#include "optimization/mpc/lid_angle_estimator.h"
#include "optimization/mpc/mpc_controller.h"
#include "optimization/mpc/plan_worker.h"
#include "optimization/tracking/gait_controller.h"
#include "sim/eval/evaluator.h"
#include "sim/sensing/tactile_encoder.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_env.h"

namespace t2m::optimization {
namespace {

class MpcTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = std::make_shared<const sim::Scene>(sim::SceneParams{});
    params_.knots = 20;
    solver_ = new GaitSolver(*scene_, DefaultGait(), params_);
    cold_ = new GaitSolveResult(solver_->Solve());
  }
  static void TearDownTestSuite() {
    delete cold_;
    delete solver_;
    scene_.reset();
  }
  static std::shared_ptr<const sim::Scene> scene_;
  static GaitNlpParams params_;
  static GaitSolver* solver_;
  static GaitSolveResult* cold_;
};
std::shared_ptr<const sim::Scene> MpcTest::scene_;
GaitNlpParams MpcTest::params_;
GaitSolver* MpcTest::solver_ = nullptr;
GaitSolveResult* MpcTest::cold_ = nullptr;

TEST_F(MpcTest, AWarmReSolveFromTheMeasuredStartIsCheaperAndLandsThere) {
  ASSERT_TRUE(cold_->ok()) << cold_->solver_message;
  GaitSolver solver(*scene_, DefaultGait(), params_);
  solver.WarmStartFrom(solver_->last_solution());
  ASSERT_TRUE(solver.warm());
  // The hand measured a little off the plan's first knot, the lid turned.
  GaitStart start;
  start.lid_angle = 0.7;
  start.has_hand = true;
  start.hand = cold_->trajectory.q[0];
  start.hand[1] += 0.05;  // FF J3
  const GaitSolveResult warm = solver.Solve(start);
  ASSERT_TRUE(warm.ok()) << warm.solver_message;
  EXPECT_LT(warm.iterations, cold_->iterations / 2)
      << "warm " << warm.iterations << " vs cold " << cold_->iterations;
  EXPECT_LT(warm.max_violation, 1e-4);
  EXPECT_DOUBLE_EQ(warm.trajectory.lid_angle[0], 0.0);  // relative to start
  EXPECT_GT(warm.trajectory.rotation, 0.2);
  // The pull moved knot 0 toward the measured hand.
  EXPECT_LT(std::abs(warm.trajectory.q[0][1] - start.hand[1]),
            std::abs(cold_->trajectory.q[0][1] - start.hand[1]));
  EXPECT_THROW(solver.WarmStartFrom(GaitWarmStart{{1.0}, {}, {}, {}, 0}),
               std::invalid_argument);
}

// On the polygons the faces move with the lid: a plan from a perturbed lid
// angle holds every pad on a face there (the independent check in that
// lid's frame), where the lid-0 plan would press into or miss the faces.
TEST(MpcReplan, APerturbedLidAngleKeepsEveryHoldOnAFace) {
  for (const char* shape : {"square", "hexagon"}) {
    SCOPED_TRACE(shape);
    sim::SceneParams sp;
    sp.lid.shape = sim::ParseLidShape(shape);
    const sim::Scene scene(sp);
    GaitNlpParams params;
    params.knots = 20;
    GaitSolver solver(scene, DefaultGait(), params);
    const GaitSolveResult cold = solver.Solve();
    ASSERT_TRUE(cold.ok()) << cold.solver_message;
    GaitStart start;
    start.lid_angle = 0.37;  // rad: a face is far from where it was
    const GaitSolveResult warm = solver.Solve(start);
    ASSERT_TRUE(warm.ok()) << warm.solver_message;
    EXPECT_DOUBLE_EQ(warm.trajectory.start_lid_angle, 0.37);
    const GaitCheck replanned = CheckGait(scene, warm.trajectory);
    EXPECT_LT(replanned.hold_depth_error, 1e-4) << replanned.Describe();
    EXPECT_GE(replanned.min_holding, 3);
    GaitTrajectory stale = cold.trajectory;  // the old plan, lid moved
    stale.start_lid_angle = 0.37;
    EXPECT_GT(CheckGait(scene, stale).hold_depth_error, 2e-3)
        << "the faces did not move: the check would not see a stale plan";
  }
}

// Real time: a plan that is not ready at the boundary is dropped and the
// current plan repeats (here Act runs far faster than Ipopt solves).
TEST_F(MpcTest, ALateSolveKeepsThePreviousPlan) {
  const sim::EnvParams env = sim::ParseEnvConfig("", {});
  const std::shared_ptr<const sim::TactileEncoder> encoder =
      sim::MakeTactileEncoder("pooled", env.scene.taxels_per_finger);
  const auto pregrasp = sim::LidEnv::PregraspPose(*scene_, env);
  MpcParams params;
  params.wait_for_plans = false;
  MpcController mpc(scene_, cold_->trajectory, solver_->last_solution(),
                    pregrasp, params);
  mpc.Reset(sim::ControlContextFor(env));
  sim::LidEnv lid_env(*scene_, env, encoder, pregrasp);
  lid_env.Reset(1);
  std::vector<double> obs(lid_env.layout().obs_dim);
  lid_env.ObservationDouble(obs.data());
  double action[sim::kNumHandJoints];
  for (int t = 0; t < 200; ++t) {  // ~5 cycles in microseconds
    sim::ControlFeedback feedback;
    feedback.lid_angle_known = true;
    feedback.lid_angle = 0.5;  // a new start for every plan it asks for
    mpc.Observe(feedback);
    mpc.Act(lid_env.layout(), obs.data(), action);
  }
  const MpcStats& s = mpc.stats();
  EXPECT_GE(s.late, 1);
  // Every request but the newest was used in time, failed or dropped late.
  EXPECT_EQ(s.used + s.failed + s.late, s.requested - 1);
  if (s.used == 0) {  // (a machine stalled for a whole solve may use one)
    EXPECT_DOUBLE_EQ(mpc.plan().start_lid_angle, 0.0) << "a late plan was used";
  }
  for (double a : action) EXPECT_TRUE(std::isfinite(a));
}

TEST_F(MpcTest, TheWorkerAnswersTheNewestRequestAndDropsReplacedOnes) {
  PlanWorker worker(scene_, DefaultGait(), params_, solver_->last_solution());
  GaitStart start;
  start.lid_angle = 0.3;
  const int64_t first = worker.Request(start);
  const int64_t second = worker.Request(start);  // replaces or follows
  EXPECT_GT(second, first);
  const std::optional<PlanResult> result = worker.Take(second, true);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->id, second);
  EXPECT_TRUE(result->solve.ok()) << result->solve.solver_message;
  EXPECT_FALSE(worker.Take(first, true).has_value());    // replaced or taken
  EXPECT_FALSE(worker.Take(second, false).has_value());  // taken once
}

// Tracking the gait in the env, the estimate from the holding pads follows
// the true lid angle: the same sign and within a factor of two.
TEST_F(MpcTest, TheFingertipLidEstimateFollowsTheLid) {
  const sim::EnvParams env = sim::ParseEnvConfig("", {});
  const sim::Scene scene(env.scene);
  const std::shared_ptr<const sim::TactileEncoder> encoder =
      sim::MakeTactileEncoder("pooled", env.scene.taxels_per_finger);
  sim::LidEnv lid_env(scene, env, encoder,
                      sim::LidEnv::PregraspPose(scene, env));
  GaitController gait(cold_->trajectory, sim::LidEnv::PregraspPose(scene, env),
                      AtOptimizedSpeed());
  gait.Reset(sim::ControlContextFor(env));
  lid_env.Reset(5);
  LidAngleEstimator estimator(scene);
  std::vector<double> obs(lid_env.layout().obs_dim);
  double action[sim::kNumHandJoints];
  auto joints = [&] {
    sim::JointValues q;
    for (int j = 0; j < sim::kNumHandJoints; ++j)
      q[j] = lid_env.data()->qpos[scene.index().joint_qpos[j]];
    return q;
  };
  estimator.Reset(scene.LidAngle(lid_env.data()), joints());
  const double start = scene.LidAngle(lid_env.data());
  const GaitTrajectory& plan = cold_->trajectory;
  const double dt = env.PolicyDt();
  for (int t = 0; t < 240; ++t) {
    lid_env.ObservationDouble(obs.data());
    gait.Act(lid_env.layout(), obs.data(), action);
    lid_env.Step(action);
    std::array<bool, sim::kNumFingers> holding{};
    const double cycle = (t + 1) * dt - 0.3;
    if (cycle > 0) {
      const double phase = std::fmod(cycle / plan.params.period, 1.0);
      const int k =
          std::min(static_cast<int>(phase * plan.knots()), plan.knots() - 1);
      for (int f = 0; f < sim::kNumFingers; ++f)
        holding[f] = plan.schedule.contact[k][f];
    }
    estimator.Update(joints(), holding);
  }
  const double truth = scene.LidAngle(lid_env.data()) - start;
  const double estimated = estimator.angle() - start;
  ASSERT_GT(truth, 0.2) << "the gait did not turn the lid";
  EXPECT_GT(estimated, 0.5 * truth);
  EXPECT_LT(estimated, 2.0 * truth);
}

TEST_F(MpcTest, ClosedLoopTurnsTheLidAndIsReproducible) {
  const sim::EnvParams env = sim::ParseEnvConfig("", {});
  const auto pregrasp = sim::LidEnv::PregraspPose(*scene_, env);
  const sim::ControllerFactory factory = [&] {
    auto c = std::make_unique<MpcController>(
        scene_, cold_->trajectory, solver_->last_solution(), pregrasp);
    return std::unique_ptr<sim::Controller>(std::move(c));
  };
  sim::EvalParams eval;
  eval.agents = 1;
  eval.steps = 180;  // 3 s: the approach and a few replanned cycles
  eval.threads = 1;
  const std::shared_ptr<const sim::TactileEncoder> encoder =
      sim::MakeTactileEncoder("pooled", env.scene.taxels_per_finger);
  const sim::EnvAssembly assembly(env, encoder);
  const sim::EvalResult a = sim::Evaluate(assembly, factory, eval);
  const sim::EvalResult b = sim::Evaluate(assembly, factory, eval);
  EXPECT_GT(a.agents[0].rotation, 0.2) << "rad in 3 s";
  EXPECT_EQ(a.agents[0].rotation, b.agents[0].rotation);
  // Replanned for real: the controller's own statistics.
  MpcController probe(scene_, cold_->trajectory, solver_->last_solution(),
                      pregrasp);
  probe.Reset(sim::ControlContextFor(env));
  sim::LidEnv lid_env(*scene_, env, encoder, pregrasp);
  lid_env.Reset(1);
  std::vector<double> obs(lid_env.layout().obs_dim);
  double action[sim::kNumHandJoints];
  for (int t = 0; t < 120; ++t) {
    lid_env.ObservationDouble(obs.data());
    sim::ControlFeedback feedback;
    feedback.lid_angle_known = true;
    feedback.lid_angle = scene_->LidAngle(lid_env.data());
    probe.Observe(feedback);
    probe.Act(lid_env.layout(), obs.data(), action);
    lid_env.Step(action);
  }
  EXPECT_GE(probe.stats().used, 1);
  EXPECT_EQ(probe.stats().late, 0);  // simulation waits for its plans
  EXPECT_EQ(probe.stats().failed, 0);
  EXPECT_NE(probe.Summary().find("re-solves used"), std::string::npos);
  EXPECT_NE(probe.Summary().find("lid measured"), std::string::npos);
}

}  // namespace
}  // namespace t2m::optimization
