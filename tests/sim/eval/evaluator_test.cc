// The evaluator: a controller that throws on a worker fails the evaluation
// with its error; an env assembly without an encoder is refused. The demo
// recorder keeps the episodes that turned the lid furthest.
#include "sim/eval/evaluator.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/control/scripted_twist.h"
#include "sim/eval/demo_recorder.h"
#include "sim/task/action_space.h"
#include "sim/task/lid_env.h"

namespace t2m::sim {
namespace {

TEST(Evaluator, AControllerThatThrowsFailsTheEvaluationCleanly) {
  EnvParams p;
  EvalParams e;
  e.agents = 4;
  e.steps = 2;
  e.threads = 2;
  const EnvAssembly env(p);
  EXPECT_THROW(Evaluate(
                   env,
                   []() -> std::unique_ptr<Controller> {
                     throw std::runtime_error("cannot load the policy");
                   },
                   e),
               std::runtime_error);
}

TEST(EnvAssembly, NeedsAnEncoder) {
  EXPECT_THROW(EnvAssembly(EnvParams{}, nullptr), std::invalid_argument);
}

// Episode id -> lid rotation (sum of lid_delta) in a demos.csv text.
std::map<int, double> RotationPerEpisode(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header: ...,reward,lid_delta,done
  std::map<int, double> rotation;
  while (std::getline(in, line)) {
    const size_t done = line.rfind(','), delta = line.rfind(',', done - 1);
    rotation[std::stoi(line)] +=
        std::stod(line.substr(delta + 1, done - delta - 1));
  }
  return rotation;
}

TEST(DemoRecorder, KeepsTheEpisodesThatTurnedTheLidFurthest) {
  const EnvAssembly env{EnvParams{}};
  ScriptedTwistController controller(env.scene(), env.pregrasp());
  DemoParams demo;
  demo.episodes = 4;
  demo.steps = 60;
  const DemoSummary all = RecordDemos(env, controller, demo);
  demo.keep_best = 2;
  const DemoSummary best = RecordDemos(env, controller, demo);
  const auto every = RotationPerEpisode(all.demos_csv);
  const auto kept = RotationPerEpisode(best.demos_csv);
  ASSERT_EQ(every.size(), 4u);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(best.recorded, 4);
  EXPECT_EQ(best.kept, 2);
  // Each kept episode is the recorded one, and turned at least as far as
  // every dropped one.
  for (const auto& [id, rotation] : kept) {
    EXPECT_NEAR(rotation, every.at(id), 1e-9);
    for (const auto& [other, r] : every) {
      if (!kept.count(other)) {
        EXPECT_GE(rotation, r);
      }
    }
  }
  EXPECT_GE(best.mean_rotation, best.recorded_mean_rotation);
  EXPECT_NEAR(best.recorded_mean_rotation, all.mean_rotation, 1e-9);
  demo.keep_best = 5;
  EXPECT_THROW(RecordDemos(env, controller, demo), std::invalid_argument);
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

// On the coupled hand the demos are 18-d (one J0 per finger) and replaying
// them, expanded, from the same seed gives the recorded lid motion: what a
// policy cloning them sees is what the controller did.
TEST(DemoRecorder, CoupledDemosAreEighteenDimensionalAndReplayExactly) {
  EnvParams p;
  p.scene.hand.actuation = HandActuation::kCoupled;
  const EnvAssembly env(p);
  ScriptedTwistController controller(env.scene(), env.pregrasp());
  DemoParams demo;
  demo.episodes = 1;
  demo.steps = 30;
  const DemoSummary summary = RecordDemos(env, controller, demo);
  std::istringstream in(summary.demos_csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = SplitCsv(line);
  std::vector<int> act;
  int lid_delta = -1;
  for (int i = 0; i < static_cast<int>(header.size()); ++i) {
    if (header[i].rfind("act_", 0) == 0) act.push_back(i);
    if (header[i] == "lid_delta") lid_delta = i;
  }
  ASSERT_EQ(act.size(), 18u);
  const ActionSpace space(HandActuation::kCoupled);
  auto replay = env.MakeEnv();
  replay->Reset(demo.seed);
  double turned = 0;
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = SplitCsv(line);
    double policy[18], joint[kNumHandJoints];
    for (int i = 0; i < 18; ++i) policy[i] = std::stod(cells[act[i]]);
    space.Expand(policy, joint);
    const StepResult r = replay->Step(joint);
    // The CSV keeps 7 significant digits of each action.
    EXPECT_NEAR(r.lid_delta, std::stod(cells[lid_delta]), 1e-5) << rows;
    turned += r.lid_delta;
    ++rows;
  }
  EXPECT_EQ(rows, 30);
  EXPECT_GT(turned, 0.01);  // the scripted twist turns the lid
}

}  // namespace
}  // namespace t2m::sim
