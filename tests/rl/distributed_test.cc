// Distributed PPO on loopback: the rendezvous and its errors, the exact merges
// (normalizer moments, gradient average) against one process holding every
// sample, and trainers on two ranks keeping bit identical parameters. Ranks are
// threads here, each with its own c10d store connection and Gloo group over
// 127.0.0.1 TCP (the CLI tests run them as processes).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <functional>
#include <future>
#include <string>
#include <vector>

#include "error_of.h"
#include "flat_parameters.h"
#include "point_mass_env.h"
#include "rl/distributed/launch_settings.h"
#include "rl/distributed/process_group.h"
#include "rl/distributed/rank_merge.h"
#include "rl/ppo_trainer.h"
#include "tiny_ppo.h"

namespace t2m::rl::distributed {
namespace {

LaunchSettings Rank(int rank, int world, int port, double timeout = 20) {
  LaunchSettings s;
  s.rank = s.local_rank = rank;
  s.world_size = world;
  s.master_port = port;
  s.timeout_s = timeout;
  return s;
}

// Runs body(group) on `world` ranks (threads) and returns their results.
template <typename T>
std::vector<T> OnRanks(int world, const std::function<T(ProcessGroup&)>& body) {
  const int port = FreeLoopbackPort();
  std::vector<std::future<T>> ranks;
  for (int r = 0; r < world; ++r)
    ranks.push_back(std::async(std::launch::async, [=, &body] {
      ProcessGroup group(Rank(r, world, port));
      return body(group);
    }));
  std::vector<T> out;
  for (auto& f : ranks) out.push_back(f.get());
  return out;
}

TEST(Rendezvous, AWorldSizeMismatchIsNamedOnBothSides) {
  const int port = FreeLoopbackPort();
  auto zero = std::async(std::launch::async, [&] {
    return ErrorOf([&] { ProcessGroup g(Rank(0, 2, port, 5)); });
  });
  auto one = std::async(std::launch::async, [&] {
    return ErrorOf([&] { ProcessGroup g(Rank(1, 3, port, 5)); });
  });
  const std::string e0 = zero.get(), e1 = one.get();
  EXPECT_NE(e0.find("WORLD_SIZE mismatch: rank 1 has WORLD_SIZE=3"),
            std::string::npos)
      << e0;
  EXPECT_NE(e1.find("WORLD_SIZE mismatch: rank 0 has WORLD_SIZE=2"),
            std::string::npos)
      << e1;
}

TEST(Rendezvous, AMissingRankAndAnUnreachableStoreAreNamedWithinTheTimeout) {
  const auto start = std::chrono::steady_clock::now();
  const std::string alone =
      ErrorOf([] { ProcessGroup g(Rank(0, 2, FreeLoopbackPort(), 1)); });
  EXPECT_NE(alone.find("rank 1 did not join within 1 s"), std::string::npos)
      << alone;
  const std::string nobody =
      ErrorOf([] { ProcessGroup g(Rank(1, 2, FreeLoopbackPort(), 1)); });
  EXPECT_NE(nobody.find("cannot reach rank 0's store at 127.0.0.1:"),
            std::string::npos)
      << nobody;
  EXPECT_LT(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count(),
      10.0);
}

TEST(Rendezvous, ARankTakenTwiceIsRefused) {
  const int port = FreeLoopbackPort();
  std::vector<std::future<std::string>> ranks;
  // World size 3 with no rank 2: rank 0 keeps its store up (waiting for
  // rank 2) until both rank-1 processes have tried to join.
  for (int r : {0, 1, 1})
    ranks.push_back(std::async(std::launch::async, [=] {
      return ErrorOf([&] { ProcessGroup g(Rank(r, 3, port, 3)); });
    }));
  int taken = 0;
  for (auto& f : ranks)
    taken += f.get().find("RANK=1 is already taken") != std::string::npos;
  EXPECT_EQ(taken, 1);
}

// Rows of one rank: different sizes and offsets, so the merge is not trivial.
std::vector<float> RowsOf(int rank, int count, int dim) {
  std::vector<float> rows(count * dim);
  for (int i = 0; i < count; ++i)
    for (int j = 0; j < dim; ++j)
      rows[i * dim + j] =
          float(std::sin(0.37 * i + j + 5 * rank) * (1 + rank) + 3 * rank);
  return rows;
}

TEST(RankMerge, MergedMomentsEqualOneProcessHoldingEveryRow) {
  const int dim = 3;
  const int counts[2] = {40, 17};
  auto merged = OnRanks<RunningMeanStd>(2, [&](ProcessGroup& g) {
    const auto rows = RowsOf(g.rank(), counts[g.rank()], dim);
    RunningMeanStd stats(dim);
    stats.Update(RowsOf(9, 5, dim).data(), 5);  // the shared history
    stats.Merge(AllReduceMoments(
        g, {Moments::Of(rows.data(), counts[g.rank()], dim)})[0]);
    return stats;
  });
  RunningMeanStd one(dim);
  one.Update(RowsOf(9, 5, dim).data(), 5);
  for (int r = 0; r < 2; ++r)
    one.Update(RowsOf(r, counts[r], dim).data(), counts[r]);
  for (const RunningMeanStd& m : merged) {
    EXPECT_DOUBLE_EQ(m.count(), one.count());
    for (int j = 0; j < dim; ++j) {
      EXPECT_NEAR(m.mean()[j], one.mean()[j], 1e-12);
      EXPECT_NEAR(m.var()[j], one.var()[j], 1e-12);
    }
  }
  // Bit identical on both ranks.
  EXPECT_EQ(merged[0].mean(), merged[1].mean());
  EXPECT_EQ(merged[0].var(), merged[1].var());
}

TEST(RankMerge, AveragedGradientsEqualTheGradientOfTheWholeMinibatch) {
  torch::manual_seed(3);
  torch::nn::Linear reference(4, 2);
  const torch::Tensor x = torch::randn({8, 4}), y = torch::randn({8, 2});
  auto loss_on = [&](torch::nn::Linear& net, const torch::Tensor& xs,
                     const torch::Tensor& ys) {
    net->zero_grad();
    torch::mse_loss(net(xs), ys).backward();
  };
  loss_on(reference, x, y);
  auto grads = OnRanks<std::vector<torch::Tensor>>(2, [&](ProcessGroup& g) {
    torch::nn::Linear net(4, 2);
    {
      torch::NoGradGuard no_grad;
      for (size_t i = 0; i < net->parameters().size(); ++i)
        net->parameters()[i].copy_(reference->parameters()[i]);
    }
    // Equal halves: the mean of the halves' mean losses is the whole's.
    loss_on(net, x.slice(0, 4 * g.rank(), 4 * g.rank() + 4),
            y.slice(0, 4 * g.rank(), 4 * g.rank() + 4));
    std::vector<double> scalars{double(g.rank()), 10.0};
    AverageGradients(g, net->parameters(), scalars);
    EXPECT_DOUBLE_EQ(scalars[0], 0.5);
    EXPECT_DOUBLE_EQ(scalars[1], 10.0);
    std::vector<torch::Tensor> out;
    for (auto& p : net->parameters()) out.push_back(p.grad().clone());
    return out;
  });
  for (size_t i = 0; i < grads[0].size(); ++i) {
    EXPECT_TRUE(torch::equal(grads[0][i], grads[1][i]));
    EXPECT_TRUE(torch::allclose(grads[0][i], reference->parameters()[i].grad(),
                                1e-5, 1e-6));
  }
}

PpoParams TinyPpo() {
  PpoParams p = TinyPpoParams();
  p.checkpoint_every = 3;
  p.seed = 5;
  p.learning_rate = 3e-3;
  return p;
}

struct RankRun {
  std::vector<float> parameters;
  std::vector<double> obs_mean, value_var;
  double obs_count = 0, learning_rate = 0;
  long env_steps = 0;
  std::vector<float> first_obs;  // of the last rollout, to see the data differ
};

TEST(DistributedPpo, ParametersAndNormalizersStayBitIdenticalOnEveryRank) {
  const int iterations = 5;
  for (bool overlap : {false, true}) {
    auto runs = OnRanks<RankRun>(2, [&](ProcessGroup& g) {
      PointMassEnv env(4);
      PpoParams p = TinyPpo();
      p.overlap = overlap;
      PpoTrainer trainer(env, p, &g);
      for (int i = 0; i < iterations; ++i) trainer.Iterate();
      RankRun r;
      r.parameters = FlatParameters(trainer.model());
      r.obs_mean = trainer.normalizers().obs.mean();
      r.obs_count = trainer.normalizers().obs.count();
      r.value_var = trainer.normalizers().value.var();
      r.env_steps = trainer.env_steps();
      const auto obs = trainer.last_rollout().obs.contiguous();
      r.first_obs.assign(obs.data_ptr<float>(), obs.data_ptr<float>() + 6);
      return r;
    });
    EXPECT_EQ(runs[0].parameters, runs[1].parameters) << "overlap " << overlap;
    EXPECT_EQ(runs[0].obs_mean, runs[1].obs_mean);
    EXPECT_EQ(runs[0].value_var, runs[1].value_var);
    // Both ranks' samples counted: 2 ranks × 4 envs × 8 steps per iteration.
    EXPECT_NEAR(runs[0].obs_count, 2.0 * 4 * 8 * iterations, 1e-3);
    EXPECT_EQ(runs[0].env_steps, 2L * 4 * 8 * iterations);
    // Each rank has its own envs and noise.
    EXPECT_NE(runs[0].first_obs, runs[1].first_obs);
  }
}

TEST(DistributedPpo, EveryRankStartsFromRankZerosState) {
  auto runs = OnRanks<std::vector<float>>(2, [&](ProcessGroup& g) {
    PointMassEnv env(4);
    PpoParams p = TinyPpo();
    p.seed = 100 + g.rank();  // different initializations before the sync
    PpoTrainer trainer(env, p, &g);
    return FlatParameters(trainer.model());
  });
  EXPECT_EQ(runs[0], runs[1]);
}

TEST(DistributedPpo, AFailedRankIsNamedByTheOthers) {
  const int port = FreeLoopbackPort();
  auto survivor = std::async(std::launch::async, [&] {
    ProcessGroup g(Rank(0, 2, port, 10));
    torch::Tensor t = torch::ones({4});
    g.AllReduceSum(t, "first all-reduce");
    return ErrorOf([&] { g.AllReduceSum(t, "second all-reduce"); });
  });
  {
    ProcessGroup g(Rank(1, 2, port, 10));
    torch::Tensor t = torch::ones({4});
    g.AllReduceSum(t, "first all-reduce");
    EXPECT_EQ(t[0].item<float>(), 2.0f);
    g.ReportFailure("training diverged at iteration 7");
  }  // rank 1 leaves: its connections close
  const std::string error = survivor.get();
  EXPECT_NE(error.find("rank 1 failed: training diverged at iteration 7"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("second all-reduce failed on rank 0/2"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace t2m::rl::distributed
