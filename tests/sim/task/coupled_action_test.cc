// The coupled hand's 18-d action space (hand.actuation coupled): one J0
// action per FF..LF finger in its J2 slot, expanded to J1 and J2, reduced
// as their mean; the env, the batch and the demos act in it.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/task/action_space.h"
#include "sim/task/env_assembly.h"
#include "tests/sim/task/quiet_params.h"

namespace t2m::sim {
namespace {

int JointIndex(const std::string& name) {
  for (int i = 0; i < kNumHandJoints; ++i)
    if (name == kHandJoints[i].name) return i;
  return -1;
}

TEST(ActionSpace, IndependentIsTheIdentityOnTwentyTwoJoints) {
  const ActionSpace space(HandActuation::kIndependent);
  ASSERT_EQ(space.dim(), kNumHandJoints);
  std::vector<double> in(kNumHandJoints), out(kNumHandJoints), back(22);
  for (int i = 0; i < kNumHandJoints; ++i) in[i] = 0.04 * i - 0.4;
  space.Expand(in.data(), out.data());
  EXPECT_EQ(out, in);
  space.Reduce(out.data(), back.data());
  EXPECT_EQ(back, in);
}

TEST(ActionSpace, CoupledHasOneJ0PerFingerInItsJ2Slot) {
  const ActionSpace space(HandActuation::kCoupled);
  ASSERT_EQ(space.dim(), 18);
  EXPECT_EQ(space.joint(0), JointIndex("rh_FFJ4"));
  EXPECT_EQ(space.joint(2), JointIndex("rh_FFJ2"));  // FF's J0
  EXPECT_EQ(space.joint(3), JointIndex("rh_MFJ4"));
  EXPECT_EQ(space.joint(17), JointIndex("rh_THJ1"));
  for (int i = 0; i < space.dim(); ++i) {
    const std::string name = kHandJoints[space.joint(i)].name;
    EXPECT_FALSE(IsCoupledJoint(name) && name.back() == '1') << name;
  }
  std::vector<double> policy(18), joint(kNumHandJoints, 9.0), back(18);
  for (int i = 0; i < 18; ++i) policy[i] = 0.05 * i - 0.3;
  space.Expand(policy.data(), joint.data());
  for (double v : joint) EXPECT_NE(v, 9.0);  // every joint written
  EXPECT_EQ(joint[JointIndex("rh_FFJ1")], policy[2]);
  EXPECT_EQ(joint[JointIndex("rh_FFJ2")], policy[2]);
  EXPECT_EQ(joint[JointIndex("rh_LFJ1")], joint[JointIndex("rh_LFJ2")]);
  EXPECT_EQ(joint[JointIndex("rh_THJ1")], policy[17]);  // the thumb is not
  space.Reduce(joint.data(), back.data());
  EXPECT_EQ(back, policy);
  // A 22-d split J1 0.8 / J2 0.2 reduces to the J0 action 0.5.
  joint[JointIndex("rh_MFJ1")] = 0.8;
  joint[JointIndex("rh_MFJ2")] = 0.2;
  space.Reduce(joint.data(), back.data());
  EXPECT_DOUBLE_EQ(back[5], 0.5);
}

EnvParams CoupledParams() {
  EnvParams p = QuietParams();
  p.scene.hand.actuation = HandActuation::kCoupled;
  return p;
}

// On a coupled hand only J1 + J2 reaches the tendon: a J1/J2 split and its
// mean (the 18-d action they reduce to) drive the hand identically; only
// the held targets, which no actuator sees apart, differ.
TEST(CoupledEnv, ASplitAndItsMeanMoveTheHandIdentically) {
  const EnvAssembly assembly(CoupledParams());
  auto split = assembly.MakeEnv(), mean = assembly.MakeEnv();
  split->Reset(3);
  mean->Reset(3);
  const JointValues start = split->CurrentState().target;
  const int j1 = JointIndex("rh_FFJ1"), j2 = JointIndex("rh_FFJ2");
  double a[kNumHandJoints] = {}, b[kNumHandJoints] = {};
  a[j1] = 0.9, a[j2] = 0.1;
  b[j1] = b[j2] = 0.5;
  for (int t = 0; t < 4; ++t) {
    split->Step(a);
    mean->Step(b);
  }
  const mjModel* m = assembly.scene().model();
  for (int q = 0; q < m->nq; ++q)
    EXPECT_NEAR(split->data()->qpos[q], mean->data()->qpos[q], 1e-12) << q;
  const int j0 = assembly.scene().index().coupled[0].actuator;
  EXPECT_NEAR(split->data()->ctrl[j0], mean->data()->ctrl[j0], 1e-12);
  EXPECT_GT(mean->data()->ctrl[j0], start[j1] + start[j2]);
  const JointValues split_target = split->CurrentState().target;
  EXPECT_GT(split_target[j1] - start[j1], split_target[j2] - start[j2]);
}

TEST(CoupledEnv, TheBatchTakesEighteenActionsPerEnv) {
  const EnvAssembly coupled(CoupledParams());
  EXPECT_EQ(coupled.MakeBatch(2, 1, 1)->action_dim(), 18);
  const EnvAssembly independent(QuietParams());
  EXPECT_EQ(independent.MakeBatch(2, 1, 1)->action_dim(), kNumHandJoints);
}

}  // namespace
}  // namespace t2m::sim
