// Overlapped PPO (ppo.overlap): the rollout an iteration updates on was
// collected by the policy from before the previous update, its stored
// log-probabilities are that behaviour policy's, every rollout is used
// exactly once, and runs resume bit for bit from a checkpoint boundary.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdio>
#include <string>
#include <vector>

#include "flat_parameters.h"
#include "point_mass_env.h"
#include "rl/ppo_trainer.h"
#include "tiny_ppo.h"

namespace t2m::rl {
namespace {

PpoParams OverlapParams(bool overlap) {
  PpoParams p = TinyPpoParams();
  p.checkpoint_every = 5;
  p.seed = 11;
  p.learning_rate = 3e-3;
  p.overlap = overlap;
  return p;
}

std::vector<torch::Tensor> Snapshot(ActorCritic& model) {
  std::vector<torch::Tensor> out;
  for (const auto& p : model->parameters()) out.push_back(p.detach().clone());
  return out;
}

// Log-probabilities of the rollout's actions under `weights`.
torch::Tensor LogProbsUnder(const std::vector<torch::Tensor>& weights,
                            const Rollout& r, const ActorCriticShape& shape) {
  torch::NoGradGuard no_grad;
  ActorCritic model(shape, 0.0);
  auto params = model->parameters();
  for (size_t i = 0; i < params.size(); ++i) params[i].copy_(weights[i]);
  return GaussianLogProb(model->Mean(r.obs), model->log_std(), r.actions);
}

TEST(Overlap, RatiosAreAgainstThePolicyFromBeforeTheLastUpdate) {
  PointMassEnv env(4);
  PpoTrainer trainer(env, OverlapParams(true));
  const ActorCriticShape shape = trainer.model()->shape();
  std::vector<std::vector<torch::Tensor>> before;  // weights before iteration
  for (int i = 0; i < 4; ++i) {
    before.push_back(Snapshot(trainer.model()));
    const IterationStats s = trainer.Iterate();
    const Rollout& r = trainer.last_rollout();
    EXPECT_EQ(s.rollout_index, i);
    // Iteration 0 starts at a boundary (collected synchronously); later
    // ones update on a rollout collected while the previous update ran.
    const int behaviour = i == 0 ? 0 : i - 1;
    EXPECT_EQ(s.policy_lag, i == 0 ? 0 : 1) << "iteration " << i;
    const auto stored = r.log_probs;
    EXPECT_TRUE(torch::allclose(
        stored, LogProbsUnder(before[behaviour], r, shape), 1e-5, 1e-5))
        << "iteration " << i << ": stored log-probs are not the behaviour's";
    if (i > 0) {  // and not the learner's at the start of this update
      EXPECT_FALSE(torch::allclose(stored, LogProbsUnder(before[i], r, shape),
                                   1e-5, 1e-5))
          << "iteration " << i;
    }
  }
}

TEST(Overlap, EveryRolloutIsUsedOnceAndNoneSkipped) {
  PointMassEnv env(4);
  const PpoParams p = OverlapParams(true);
  PpoTrainer trainer(env, p);
  for (int i = 0; i < 12; ++i) {
    const IterationStats s = trainer.Iterate();
    EXPECT_EQ(s.rollout_index, i);
    EXPECT_EQ(s.env_steps, (i + 1L) * p.num_envs * p.horizon);
    // The env ran this iteration's rollouts plus at most one collected
    // ahead (none across a checkpoint boundary).
    const long used = (i + 1L) * p.horizon;
    const bool boundary_next = (i + 1) % p.checkpoint_every == 0;
    EXPECT_EQ(env.batch_steps(), boundary_next ? used : used + p.horizon)
        << "iteration " << i;
  }
}

TEST(Overlap, SynchronousModeHasNoLag) {
  PointMassEnv env(4);
  PpoTrainer trainer(env, OverlapParams(false));
  for (int i = 0; i < 3; ++i) {
    const IterationStats s = trainer.Iterate();
    EXPECT_EQ(s.policy_lag, 0);
    EXPECT_EQ(s.seconds_wait, 0.0);
    EXPECT_EQ(env.batch_steps(), (i + 1L) * 8);
  }
}

TEST(Overlap, ResumesBitForBitFromABoundaryAndDiffersFromSync) {
  const std::string path = ::testing::TempDir() + "/t2m_overlap_resume.pt";
  PointMassEnv env_a(4);
  PpoTrainer a(env_a, OverlapParams(true));
  for (int i = 0; i < 8; ++i) a.Iterate();
  {
    PointMassEnv env_b(4);
    PpoTrainer b(env_b, OverlapParams(true));
    for (int i = 0; i < 5; ++i) b.Iterate();  // 5 = checkpoint_every
    b.SaveCheckpoint(path);
  }
  PointMassEnv env_c(4);
  PpoTrainer c(env_c, OverlapParams(true));
  c.LoadCheckpoint(path);
  for (int i = 0; i < 3; ++i) c.Iterate();
  EXPECT_EQ(FlatParameters(a.model()), FlatParameters(c.model()));
  // The lag is real: the synchronous run from the same seed differs.
  PointMassEnv env_s(4);
  PpoTrainer s(env_s, OverlapParams(false));
  for (int i = 0; i < 8; ++i) s.Iterate();
  EXPECT_NE(FlatParameters(a.model()), FlatParameters(s.model()));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace t2m::rl
