// The physics floor (issue 34): how far the env is from MuJoCo alone on the
// same states. Once per lid, the committed hybrid policy runs 16 agents for
// 240 policy steps and every 8th step's full MuJoCo state (mj_copyData:
// qpos, qvel, act, ctrl, warm start, ...) and the policy's action there are
// recorded. Then, from each recorded state:
//   Floor    mj_step alone, as many physics steps as one policy step takes;
//   EnvNoVirtualTorquePooledEncoder  the env's own policy step (the recorded
//            action) and observation, virtual torque off, the built-in
//            pooled tactile encoder instead of the learned one;
//   EnvNoVirtualTorque  the same with the policy's learned encoder;
//   Env      the env as trained (virtual torque on).
// Counters: simulated seconds per CPU second (sim_s_per_s), one thread.
// Shares of the env's step, from the rates: soft finger = 1 − Env/NoVt,
// learned encoder = NoVt⁻¹ − Pooled⁻¹ over Env⁻¹, the rest (tactile
// distances, reward, observation, joint loop, bookkeeping) = Pooled⁻¹ −
// Floor⁻¹ over Env⁻¹, physics = Floor⁻¹ over Env⁻¹. Run:
// build/benchmarks/floor_benchmark.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rl/policy_controller.h"
#include "rl/policy_file.h"
#include "rl/tactile_encoder_factory.h"
#include "sim/scene/mujoco_handles.h"
#include "sim/task/env_assembly.h"
#include "sim/task/env_config.h"
#include "sim/task/lid_env.h"

namespace t2m {
namespace {

constexpr int kAgents = 16, kSteps = 240, kEvery = 8;
const char* const kShapes[] = {"cylinder", "square", "hexagon"};

struct Recorded {
  std::unique_ptr<sim::EnvAssembly> env;     // as trained
  std::unique_ptr<sim::EnvAssembly> no_vt;   // virtual torque off
  std::unique_ptr<sim::EnvAssembly> pooled;  // off, and the pooled encoder
  std::vector<sim::DataPtr> states;          // full MuJoCo states
  std::vector<std::vector<double>> actions;  // the policy's, at each state
  int physics_steps = 0;                     // per policy step
  double policy_dt = 0;                      // s
};

const Recorded& Record(int shape) {
  static std::map<int, Recorded> cache;
  auto found = cache.find(shape);
  if (found != cache.end()) return found->second;
  Recorded& r = cache[shape];
  const std::string policy = std::string(T2M_SOURCE_DIR) +
                             "/models/tac2motion_hybrid_" + kShapes[shape] +
                             ".pt";
  const rl::PolicyFileInfo info = rl::ReadPolicyFile(policy);
  rl::ProvideLearnedTactileEncoders();  // the policies' learned encoders
  sim::EnvParams params =
      sim::ParseEnvConfig(info.metadata.env_config, {}, policy);
  if (!info.metadata.encoder_bytes.empty())  // as eval runs it
    params.tactile.encoder = rl::EmbeddedEncoderName(policy);
  r.env = std::make_unique<sim::EnvAssembly>(params);
  params.virtual_torque.mode = sim::VirtualTorqueMode::kOff;
  r.no_vt = std::make_unique<sim::EnvAssembly>(params);
  params.tactile.encoder = "pooled";
  r.pooled = std::make_unique<sim::EnvAssembly>(params);
  r.policy_dt = params.PolicyDt();
  r.physics_steps =
      static_cast<int>(std::lround(r.policy_dt / params.scene.timestep));
  rl::PolicyController controller(policy);
  for (int a = 0; a < kAgents; ++a) {
    const std::unique_ptr<sim::LidEnv> env = r.env->MakeEnv();
    env->Reset(1000 + a);
    std::vector<double> obs(env->layout().obs_dim);
    std::vector<double> action(sim::kNumHandJoints);
    for (int t = 0; t < kSteps; ++t) {
      env->ObservationDouble(obs.data());
      controller.Act(env->layout(), obs.data(), action.data());
      if (t % kEvery == kEvery - 1) {
        r.states.push_back(sim::MakeData(env->model()));
        mj_copyData(r.states.back().get(), env->model(), env->data());
        r.actions.push_back(action);
      }
      const sim::StepResult step = env->Step(action.data());
      if (step.terminated || step.truncated) env->Reset(5000 + a * kSteps + t);
    }
  }
  return r;
}

void Report(benchmark::State& state, const Recorded& r, long steps) {
  state.counters["sim_s_per_s"] = benchmark::Counter(
      double(steps) * r.policy_dt, benchmark::Counter::kIsRate);
  state.SetLabel(kShapes[state.range(0)]);
}

void BM_Floor(benchmark::State& state) {
  const Recorded& r = Record(state.range(0));
  const std::unique_ptr<sim::LidEnv> env = r.env->MakeEnv();
  sim::ModelPtr model(mj_copyModel(nullptr, env->model()));
  sim::DataPtr scratch = sim::MakeData(model.get());
  long steps = 0;
  for (auto _ : state) {
    for (const sim::DataPtr& s : r.states) {
      mj_copyData(scratch.get(), model.get(), s.get());
      for (int k = 0; k < r.physics_steps; ++k)
        mj_step(model.get(), scratch.get());
      ++steps;
    }
  }
  Report(state, r, steps);
}

// The env's policy step and its observation, from each recorded state.
void EnvFromStates(benchmark::State& state, const sim::EnvAssembly& assembly) {
  const Recorded& r = Record(state.range(0));
  const std::unique_ptr<sim::LidEnv> env = assembly.MakeEnv();
  env->Reset(1);
  std::vector<double> obs(env->layout().obs_dim);
  long steps = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < r.states.size(); ++i) {
      mj_copyData(env->mutable_data(), env->model(), r.states[i].get());
      env->Step(r.actions[i].data());
      env->ObservationDouble(obs.data());
      ++steps;
    }
  }
  Report(state, r, steps);
}

void BM_Env(benchmark::State& state) {
  EnvFromStates(state, *Record(state.range(0)).env);
}
void BM_EnvNoVirtualTorque(benchmark::State& state) {
  EnvFromStates(state, *Record(state.range(0)).no_vt);
}
void BM_EnvNoVirtualTorquePooledEncoder(benchmark::State& state) {
  EnvFromStates(state, *Record(state.range(0)).pooled);
}

BENCHMARK(BM_Floor)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EnvNoVirtualTorquePooledEncoder)
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EnvNoVirtualTorque)
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Env)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace t2m
