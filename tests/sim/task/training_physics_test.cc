// hwsim's randomized realities draw one episode of the training physics:
// seeded, inside the training ranges, written into the hand's model, and
// refused when the env randomizes nothing.
#include "sim/task/training_physics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/task/env_assembly.h"
#include "sim/task/env_config.h"

namespace t2m::sim {
namespace {

EnvParams RandomizedParams() {
  return ParseEnvConfig("", {"randomization.lid_friction_min=0.9",
                             "randomization.lid_friction_max=1.5",
                             "randomization.actuator_kp=[0.8, 1.1]",
                             "randomization.lid_mass=[0.8, 1.2]",
                             "randomization.lid_position=0.005"});
}

TEST(TrainingPhysics, ADrawIsSeededInsideTheRangesAndReachesTheModel) {
  const EnvParams p = RandomizedParams();
  const EnvAssembly env(p);
  const mjModel* nominal = env.scene().model();
  ModelPtr a = CopyModel(nominal), b = CopyModel(nominal),
           c = CopyModel(nominal);
  const TrainingPhysics da =
      DrawTrainingPhysics(env.scene(), p.randomization, 3, a.get());
  const TrainingPhysics db =
      DrawTrainingPhysics(env.scene(), p.randomization, 3, b.get());
  const TrainingPhysics dc =
      DrawTrainingPhysics(env.scene(), p.randomization, 4, c.get());
  EXPECT_EQ(da.Describe(), db.Describe());
  EXPECT_NE(da.Describe(), dc.Describe());
  EXPECT_GE(da.lid_friction_loss, 0.9);
  EXPECT_LE(da.lid_friction_loss, 1.5);
  EXPECT_GE(da.scales.actuator_kp, 0.8);
  EXPECT_LE(da.scales.actuator_kp, 1.1);
  EXPECT_GE(da.scales.lid_mass, 0.8);
  EXPECT_LE(da.scales.lid_mass, 1.2);
  EXPECT_LE(std::abs(da.scales.lid_offset[1]), 0.005);
  EXPECT_EQ(da.scales.joint_damping, 1.0) << "not randomized: nominal";

  const SceneIndex& index = env.scene().index();
  EXPECT_NEAR(a->dof_frictionloss[index.lid_dof],
              da.lid_friction_loss * nominal->dof_frictionloss[index.lid_dof],
              1e-12);
  EXPECT_NEAR(a->actuator_gainprm[0],
              da.scales.actuator_kp * nominal->actuator_gainprm[0], 1e-12);
  EXPECT_NEAR(a->body_mass[index.lid_body],
              da.scales.lid_mass * nominal->body_mass[index.lid_body], 1e-12);
  EXPECT_NE(a->actuator_gainprm[0], c->actuator_gainprm[0]);
}

TEST(TrainingPhysics, AnEnvThatRandomizesNoPhysicsIsRefused) {
  EnvParams p = RandomizedParams();
  EXPECT_TRUE(RandomizesPhysics(p.randomization));
  p.randomization = RandomizationParams{};
  p.randomization.lid_friction = false;
  EXPECT_FALSE(RandomizesPhysics(p.randomization));
  const EnvAssembly env(p);
  ModelPtr w = CopyModel(env.scene().model());
  try {
    DrawTrainingPhysics(env.scene(), p.randomization, 1, w.get());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("randomizes no physics"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace t2m::sim
