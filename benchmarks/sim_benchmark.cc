// mj_step on the default scene with the hand squeezing the lid (contacts
// active), and batched env throughput against raw mj_step in the same run.
// Run: build/benchmarks/sim_benchmark (see README "Results").
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "sim/batched_env.h"
#include "sim/grasp_pose.h"
#include "sim/thread_pool.h"

namespace t2m::sim {
namespace {

// The hand squeezing a 40 mm cylinder: a realistic contact load.
void BM_MjStepGrasping(benchmark::State& state) {
  const Scene scene(SceneParams{});
  const mjModel* m = scene.model();
  DataPtr d = MakeData(m);
  GraspParams squeeze;
  squeeze.standoff = -0.004;
  const auto q = SolveGraspPose(scene, d.get(), squeeze);
  scene.Reset(m, d.get());
  for (int i = 0; i < kNumHandJoints; ++i) {
    d->qpos[scene.index().joint_qpos[i]] = q[i];
    d->ctrl[scene.index().actuator[i]] = q[i];
  }
  for (int i = 0; i < 120; ++i) mj_step(m, d.get());
  long contacts = 0, steps = 0;
  for (auto _ : state) {
    mj_step(m, d.get());
    contacts += d->ncon;
    ++steps;
  }
  state.counters["contacts"] = double(contacts) / steps;
  state.counters["us_per_step"] =
      benchmark::Counter(double(steps) * 1e-6, benchmark::Counter::kIsRate |
                                                   benchmark::Counter::kInvert);
}
BENCHMARK(BM_MjStepGrasping)->Unit(benchmark::kMicrosecond);

// Raw physics of N envs (substeps × mj_step each) on the same thread pool.
void BM_RawPhysicsBatch(benchmark::State& state) {
  const int n = state.range(0), threads = state.range(1);
  EnvParams p;
  auto scene = std::make_shared<const Scene>(p.scene);
  BatchedEnv batch(scene, p, n, 1, 0);  // only to get realistic start states
  std::vector<DataPtr> data;
  for (int i = 0; i < n; ++i) {
    data.push_back(MakeData(scene->model()));
    mj_copyData(data.back().get(), batch.env(i).model(), batch.env(i).data());
  }
  ThreadPool pool(threads);
  for (auto _ : state)
    pool.ParallelFor(n, [&](int b, int e) {
      for (int i = b; i < e; ++i)
        for (int s = 0; s < p.control.substeps; ++s)
          mj_step(scene->model(), data[i].get());
    });
  state.counters["policy_steps_per_s"] = benchmark::Counter(
      double(n) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RawPhysicsBatch)
    ->Args({64, 1})
    ->Args({64, 2})
    ->Args({256, 1})
    ->Args({256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_BatchedEnvStep(benchmark::State& state) {
  const int n = state.range(0), threads = state.range(1);
  EnvParams p;
  auto scene = std::make_shared<const Scene>(p.scene);
  BatchedEnv batch(scene, p, n, threads, 0);
  std::vector<float> actions(n * kNumHandJoints, 0.0f);
  for (auto _ : state) batch.Step(actions.data());
  state.counters["policy_steps_per_s"] = benchmark::Counter(
      double(n) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BatchedEnvStep)
    ->Args({64, 1})
    ->Args({64, 2})
    ->Args({256, 1})
    ->Args({256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace t2m::sim
