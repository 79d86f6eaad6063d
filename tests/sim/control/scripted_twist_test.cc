// The scripted squeeze-and-rotate controller turns every lid the opening way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/control/scripted_twist.h"
#include "sim/sensing/tactile_encoder.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/lid_env.h"
#include "tests/sim/task/quiet_params.h"

namespace t2m::sim {
namespace {

// A scripted squeeze-and-rotate motion turns the lid the opening way.
class ScriptedTwist : public ::testing::TestWithParam<LidShape> {};

TEST_P(ScriptedTwist, TurnsTheLidInTheOpeningDirection) {
  EnvParams p = QuietParams();
  p.scene.lid.shape = GetParam();
  p.randomization.lid_friction = false;
  p.init.lid_angle_range = 0;  // the script's grasps are solved at angle 0
  const Scene scene(p.scene);
  LidEnv env(scene, p, MakeTactileEncoder("pooled", 8));
  env.Reset(11);
  ScriptedTwistController controller(scene, env.pregrasp());
  std::vector<double> obs(env.layout().obs_dim);
  double action[kNumHandJoints];
  double rr = 0;
  for (int t = 0; t < 240; ++t) {
    env.ObservationDouble(obs.data());
    controller.Act(env.layout(), obs.data(), action);
    const StepResult r = env.Step(action);
    ASSERT_FALSE(r.terminated) << "step " << t;
    rr += r.reward.terms[kTermRotation];
  }
  // Zero actions turn it by ~0.01 rad; four strokes of 0.35 rad at least 0.2.
  EXPECT_GT(env.metrics().lid_rotation, 0.2) << LidShapeName(GetParam());
  EXPECT_GT(rr, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ScriptedTwist,
                         ::testing::ValuesIn(AllLidShapes()));

}  // namespace
}  // namespace t2m::sim
