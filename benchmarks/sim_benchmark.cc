// mj_step on the default scene with the hand squeezing the lid (contacts
// active), and batched env throughput against raw mj_step in the same run.
// Run: build/benchmarks/sim_benchmark (see README "Results").
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "common/thread_pool.h"
#include "model/soft_finger_model.h"
#include "sim/kinematics/grasp_pose.h"
#include "sim/sensing/tactile_encoder_registry.h"
#include "sim/task/batched_env.h"
#include "sim/task/env_assembly.h"

namespace t2m::sim {
using common::ThreadPool;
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
}
BENCHMARK(BM_MjStepGrasping)->Unit(benchmark::kMicrosecond);

// Env overhead is measured on identical physics: both benchmarks start from
// the same warmed-up batch (fingers closed onto the lid for 20 steps) and
// then hold the targets (zero actions, no action noise), so the raw loop
// runs exactly the mj_steps the env runs.
EnvParams OverheadParams() {
  EnvParams p;
  p.randomization.action_noise = false;
  return p;
}

std::unique_ptr<BatchedEnv> WarmBatch(int n, int threads) {
  auto batch = EnvAssembly(OverheadParams()).MakeBatch(n, threads, 0);
  std::vector<float> close(n * kNumHandJoints, 0.3f);
  for (int t = 0; t < 20; ++t) batch->Step(close.data());
  return batch;
}

void BM_RawPhysicsBatch(benchmark::State& state) {
  const int n = state.range(0), threads = state.range(1);
  const auto batch = WarmBatch(n, 1);
  const mjModel* m = batch->env(0).model();
  std::vector<DataPtr> data;
  for (int i = 0; i < n; ++i) {
    data.push_back(MakeData(m));
    mj_copyData(data.back().get(), m, batch->env(i).data());
  }
  const int substeps = OverheadParams().control.substeps;
  ThreadPool pool(threads);
  long contacts = 0;
  for (auto _ : state)
    pool.ParallelFor(n, [&](int b, int e) {
      for (int i = b; i < e; ++i)
        for (int s = 0; s < substeps; ++s) mj_step(m, data[i].get());
    });
  for (const auto& d : data) contacts += d->ncon;
  state.counters["contacts_per_env"] = double(contacts) / n;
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
  const auto batch = WarmBatch(n, threads);
  std::vector<float> hold(n * kNumHandJoints, 0.0f);
  for (auto _ : state) batch->Step(hold.data());
  long contacts = 0;
  for (int i = 0; i < n; ++i) contacts += batch->env(i).data()->ncon;
  state.counters["contacts_per_env"] = double(contacts) / n;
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

// The soft-finger model per physics step with five sliding finger contacts
// (compare with BM_MjStepGrasping in the same run): arg 0 the exact
// integrator (the default), 1 CVODE (the reference).
void BM_SoftFingerModelStep(benchmark::State& state) {
  model::SoftFingerParams params;
  params.integrator = state.range(0) == 0 ? model::SoftFingerIntegrator::kExact
                                          : model::SoftFingerIntegrator::kCvode;
  state.SetLabel(state.range(0) == 0 ? "exact" : "cvode");
  model::SoftFingerModel soft(kNumFingers, params);
  std::vector<model::FingerContactInput> inputs(kNumFingers);
  for (int f = 0; f < kNumFingers; ++f) {
    inputs[f].depth = 0.0008 + 0.0001 * f;
    inputs[f].slip_velocity = 0.02 * (f + 1) * (f % 2 ? -1 : 1);
    inputs[f].lever_arm = 0.04;
  }
  long internal = 0, n = 0;
  for (auto _ : state) {
    model::StepReport report;
    benchmark::DoNotOptimize(soft.Step(inputs, 1.0 / 120, &report));
    internal += report.internal_steps;
    ++n;
  }
  state.counters["cvode_steps"] = double(internal) / n;
}
BENCHMARK(BM_SoftFingerModelStep)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace t2m::sim
