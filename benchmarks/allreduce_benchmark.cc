// The gradient all-reduce of distributed PPO on this machine: two ranks
// (threads, each with its own c10d store connection and Gloo group over
// 127.0.0.1 TCP) all-reduce the flat gradient buffer of the committed
// Tac2Motion actor-critic, as every minibatch step does. Loopback on 2 cores
// measures the software cost; README projects the network's share from it.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <future>

#include "rl/actor_critic.h"
#include "rl/checkpoint.h"
#include "rl/distributed/launch_settings.h"
#include "rl/distributed/process_group.h"

namespace t2m::rl::distributed {
namespace {

constexpr int kIterations = 200;

long GradientFloats() {
  const ActorCriticShape shape = ReadCheckpointShape(
      std::string(T2M_SOURCE_DIR) + "/models/tac2motion_cylinder.pt");
  ActorCritic model(shape, 0.0);
  long n = 0;
  for (const auto& p : model->parameters()) n += p.numel();
  return n + 2;  // + the loss and the KL
}

LaunchSettings Rank(int rank, int port) {
  LaunchSettings s;
  s.rank = s.local_rank = rank;
  s.world_size = 2;
  s.master_port = port;
  return s;
}

void BM_GradientAllReduceTwoRanks(benchmark::State& state) {
  const long floats = state.range(0) > 0 ? state.range(0) : GradientFloats();
  const int port = FreeLoopbackPort();
  auto peer = std::async(std::launch::async, [&] {
    ProcessGroup group(Rank(1, port));
    torch::Tensor buffer = torch::ones({floats});
    for (int i = 0; i < kIterations + 1; ++i)
      group.AllReduceSum(buffer, "benchmark all-reduce");
  });
  ProcessGroup group(Rank(0, port));
  torch::Tensor buffer = torch::ones({floats});
  group.AllReduceSum(buffer, "benchmark all-reduce");  // connections warm
  for (auto _ : state) group.AllReduceSum(buffer, "benchmark all-reduce");
  peer.get();
  state.counters["floats"] = static_cast<double>(floats);
  state.SetBytesProcessed(state.iterations() * floats * 4);
}
// 0: the committed policy's gradient size; then a small and a large buffer.
BENCHMARK(BM_GradientAllReduceTwoRanks)
    ->Arg(0)
    ->Arg(1 << 12)
    ->Arg(1 << 22)
    ->Iterations(kIterations)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace t2m::rl::distributed
